# Parameter fuzzing (tools/fuzz-params): a bounded, seeded run for the test suite, two parameter
# sets a chapter drawn from the declared ranges, 30 steps each on its small scenes. A longer hunt:
# ./course fuzz [NN] --minutes M.
add_test(NAME fuzz.params COMMAND ${PROJECT_SOURCE_DIR}/tools/fuzz-params ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} --runs 2 --steps 30 --seed 1)
set_tests_properties(fuzz.params PROPERTIES LABELS "fuzz" TIMEOUT 300)
