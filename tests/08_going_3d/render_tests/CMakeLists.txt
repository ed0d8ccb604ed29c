# Chapter 08's render tests (their sources are one folder up, tests/08_going_3d/render_*.cpp):
# built here so that this folder's LABELS adds ch08_render, the label the render's mutants run,
# to their own ch08 (sf_add_test gives a test one label), as liquid_tests/ does for the liquid.
set_property(DIRECTORY PROPERTY LABELS ch08_render)
set(here ${CMAKE_CURRENT_SOURCE_DIR}/..)
sf_add_test(test_08_render LABELS ch08 SOURCES ${here}/render_camera_test.cpp ${here}/render_raycast_test.cpp ${here}/render_fxaa_test.cpp
            ${here}/render_bench_test.cpp LIBS ch08_render)
# the liquid's picture with its obstacles, and the stone picked in the 3D view: the solids come
# from the chapter's library (obstacles_3d)
sf_add_test(test_08_render_solids LABELS ch08 SOURCES ${here}/render_solids_test.cpp ${here}/render_pick_test.cpp LIBS ch08)
