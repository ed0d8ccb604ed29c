# ./course lint (tools/lint): the house rules a compiler does not check, over the real tree
# (`lint`), and the lint's own tests, each rule on a small fixture tree with the failure and the
# message it must print, and a clean tree it must pass (`lint.fixtures`, run_fixtures.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME lint COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/lint)
add_test(NAME lint.fixtures COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_fixtures.py)
# Their own label, not `course`: a mutant run by label would otherwise count the lint's verdict
# on the tree (which no mutant of C++ or GLSL changes) as a test that caught it.
set_tests_properties(lint lint.fixtures PROPERTIES LABELS lint TIMEOUT 60)
