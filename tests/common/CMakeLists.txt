sf_add_test(test_common LABELS common
  SOURCES shader_test.cpp field_test.cpp limits_test.cpp params_test.cpp files_test.cpp picture_test.cpp diagnostics_test.cpp bench_test.cpp context_test.cpp compute_test.cpp
          io_contract_test.cpp display_test.cpp describe_test.cpp particles_test.cpp effects_test.cpp handle_test.cpp realtime_test.cpp)
# The real-time pace and the stiffness from the budget (app/pace.h, app/stiffness.h): pure units
# on fake clocks, in their own binary with a label of their own (`ctest -L common` takes it too,
# -L being a regex), so that their mutants (mutants.toml) run these seconds-long tests alone.
sf_add_test(test_realtime LABELS common_realtime SOURCES stiffness_test.cpp pace_test.cpp)

# The full-volume pass of the 3D chapters (gl/volume.h, shaders/lib/volume.*): every layer written,
# each fragment told its own cell, the trilinear sample exact on a linear field; a binary and a
# label of its own (in `ctest -L common` too) so that its mutants run these seconds-long tests alone.
sf_add_test(test_volume LABELS common_volume SOURCES volume_test.cpp)

# Every chapter's every display with --colorbar: a bar, or a refusal before the first step
# (colorbar_displays.py, on the chapter programs of this build).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME colorbar.every_display COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/colorbar_displays.py ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(colorbar.every_display PROPERTIES LABELS "common" TIMEOUT 900)

# --learner resolved per exercise, exercises/stubs.sha256 against the committed stubs, and
# chapter 06 run with --learner on a course copy (so it needs that program built).
sf_add_test(test_learner LABELS exercises SOURCES learner_test.cpp)
add_dependencies(test_learner ch06_shallow_water)

# The chapters' StiffnessModel against their own dt rule, and a run with stiffness = realtime in
# each chapter that has a stiffness (chapters 02, 03, 05; chapter 07 runs 03's and 05's solvers);
# a label of its own (in `ctest -L common` too) for its mutants.
sf_add_test(test_stiffness_chapters LABELS common_stiffness SOURCES stiffness_chapters_test.cpp LIBS ch03 ch05)
