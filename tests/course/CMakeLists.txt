# ./course itself: the build step in scratch course folders (a copy of the script, a stand-in
# setup step, a one-file CMake project), so that nothing here compiles the course again.
sf_add_test(test_course LABELS course SOURCES course_test.cpp)

# ./course check NN and hint NN build chapter NN's runner alone (course: compile exercises_NN):
# its link line holds its chapter's library and the chapters that one builds on, and no later
# chapter's, so a change to a later chapter compiles nothing for them.
add_test(NAME course.check_builds_only_its_chapter
  COMMAND bash -c "set -e; cd '${CMAKE_BINARY_DIR}/exercises/CMakeFiles'
    grep -q 'libch00.a' exercises_00.dir/link.txt
    ! grep -Eq 'libch0[1-7].a' exercises_00.dir/link.txt
    grep -q 'libch05.a' exercises_05.dir/link.txt
    ! grep -Eq 'libch0[67].a' exercises_05.dir/link.txt
    grep -q -- 'compile \"exercises_\$nn\"' '${PROJECT_SOURCE_DIR}/course'
    grep -q -- 'compile \"ch\$folder\"' '${PROJECT_SOURCE_DIR}/course'")
set_tests_properties(course.check_builds_only_its_chapter PROPERTIES LABELS course)

# tools/gpu-report on this machine's renderer, at the quick sizes: it names the renderer,
# prints chapter 04's methods against the CPU loop and chapter 08's two 3D scenes in frames per
# second beside the paper's; an unknown chapter or flag is refused.
add_test(NAME course.gpu_report_dry_run
  COMMAND bash -c "set -e; out=$(tools/gpu-report --dry-run --skip-tests --chapters 04,08)
    echo \"$out\"
    grep -q '^renderer: ' <<< \"$out\"
    grep -Eq '^  cpu-loop +[0-9.]+ ms wall +vs_cpu_loop +1.000' <<< \"$out\"
    grep -Eq '^  gather +[0-9.]+ ms wall' <<< \"$out\"
    grep -Eq '^chapter 08, smoke-64-100k .*: [0-9.e+]+ frames/s .*the paper: 560 frames/s' <<< \"$out\"
    grep -Eq '^chapter 08, liquid-96-125k .*: [0-9.e+]+ frames/s .*the paper: 80 frames/s' <<< \"$out\"
    ! tools/gpu-report --dry-run --skip-tests --chapters 09 2>/dev/null
    ! tools/gpu-report --bogus 2>/dev/null"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(course.gpu_report_dry_run PROPERTIES LABELS course TIMEOUT 300)
