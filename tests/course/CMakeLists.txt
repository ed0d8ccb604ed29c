# ./course itself: the build step in scratch course folders (a copy of the script, a stand-in
# setup step, a one-file CMake project), so that nothing here compiles the course again.
sf_add_test(test_course LABELS course SOURCES course_test.cpp)
