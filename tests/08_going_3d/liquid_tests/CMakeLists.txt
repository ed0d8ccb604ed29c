# Chapter 08's liquid tests (their sources are one folder up, tests/08_going_3d/liquid_*.cpp):
# built here so that this folder's LABELS adds ch08_liquid, the label the liquid's mutants run,
# to their own ch08 (sf_add_test gives a test one label).
set_property(DIRECTORY PROPERTY LABELS ch08_liquid)
set(here ${CMAKE_CURRENT_SOURCE_DIR}/..)
sf_add_test(test_08_liquid_twin LABELS ch08 SOURCES ${here}/liquid_twin_test.cpp LIBS ch08)
sf_add_test(test_08_liquid_physics LABELS ch08 SOURCES ${here}/liquid_physics_test.cpp LIBS ch08)
sf_add_test(test_08_liquid_cli LABELS ch08 SOURCES ${here}/liquid_cli_test.cpp LIBS ch08)
add_dependencies(test_08_liquid_cli ch08_going_3d bench08_going_3d)  # these tests run the programs
