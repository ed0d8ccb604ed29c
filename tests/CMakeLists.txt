# Test suites, one folder each: common/ (the framework), NN_name/ (a chapter, ctest label chNN),
# and the suites for the window, the exercises and the book. Each folder's CMakeLists.txt
# adds its binaries with sf_add_test().
include(GoogleTest)

# support/: one EGL context per test binary (a GoogleTest global environment), a main, a
# helper that runs a program and captures its exit code and output, and readers of the CSV and
# .npy files the programs write.
add_library(sf_test_support STATIC support/gl_environment.cpp support/run_command.cpp support/bench.cpp support/csv.cpp support/npy.cpp support/png.cpp support/picture_checks.cpp
            support/read_count.cpp)
target_include_directories(sf_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sf_test_support PUBLIC sf_app GTest::gtest)
target_compile_definitions(sf_test_support PUBLIC SF_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")

# What GoogleTest prints for a GTEST_SKIP: ctest counts a test whose output matches it as
# "Skipped", not "Passed", and its log (or --output-on-failure) shows the reason printed with it.
# gtest_discover_tests sets this itself from CMake 3.19 on; it is said here for the older CMake
# the project accepts, and for the window tests, which are added one by one.
set(SF_GTEST_SKIPPED "\\[  SKIPPED \\]")

# sf_add_test(name LABELS l1 [l2...] SOURCES a.cpp ... LIBS lib...)
function(sf_add_test name)
  cmake_parse_arguments(T "" "" "LABELS;SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE sf_test_support ${T_LIBS})
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" SKIP_REGULAR_EXPRESSION "${SF_GTEST_SKIPPED}"
                       DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB suite_dirs RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT suite_dirs)
foreach(dir IN LISTS suite_dirs)
  if(NOT dir STREQUAL "support" AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
