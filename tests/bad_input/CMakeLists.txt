# The bad-input table (cases.toml, run by run_cases.py): every chapter's program given what a
# learner can type wrong, each case with the exit code and the message it must give. The
# wrapper build/bin/bad_inputs runs it on this build's programs (the book's first page lists the
# table from its --csv).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_inputs
     "#!/bin/sh\n# The bad-input table on the programs beside this script (tests/bad_input/run_cases.py).\n"
     "exec '${Python3_EXECUTABLE}' '${CMAKE_CURRENT_SOURCE_DIR}/run_cases.py' \"$(dirname \"$0\")\" \"$@\"\n")
file(COPY ${CMAKE_CURRENT_BINARY_DIR}/bad_inputs DESTINATION ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
     FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

# (The test runs the script itself, not the wrapper: a tool that builds a test's programs by the
# names in its command line, tools/mutants, would take the wrapper for a target.)
add_test(NAME bad_input.table COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_cases.py ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(bad_input.table PROPERTIES LABELS "bad_input;common" TIMEOUT 300)
# A case whose expectation is wrong must fail the table: a copy of the cases with one message
# changed, run alone.
add_test(NAME bad_input.a_wrong_expectation_fails
  COMMAND bash -c "sed 's/^expect = \"unknown parameter .viscositee.\"$/expect = \"something it never says\"/' '${CMAKE_CURRENT_SOURCE_DIR}/cases.toml' > '${CMAKE_CURRENT_BINARY_DIR}/wrong.toml' && ! '${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/bad_inputs' --cases '${CMAKE_CURRENT_BINARY_DIR}/wrong.toml' --only param-unknown")
set_tests_properties(bad_input.a_wrong_expectation_fails PROPERTIES LABELS "bad_input;common" TIMEOUT 60)
