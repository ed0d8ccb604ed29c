# The window mode for real: a GLFW window with a GLX context on a virtual X display (Xvfb), the
# ImGui panel driven by synthetic input. The binary has its own main: it needs a window context,
# not the shared headless EGL one of sf_test_support.
add_executable(test_window window_test.cpp)
target_link_libraries(test_window PRIVATE ch00 ch01 GTest::gtest)

# One ctest entry per case, each in its own Xvfb, so that a failure or a skip among them shows by
# name. The cases are read from the source (CMake reconfigures when it changes): discovering them
# by running the binary would need a display at build time. `xvfb-run -a` looks for a free display
# number from -n upwards, but two xvfb-run started at once can both find the same one free and one
# of them fails to start its server; giving each case its own starting number keeps the cases of a
# parallel ctest apart (the numbers from 200 leave xvfb-run's default 99 to other users).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS window_test.cpp)
file(STRINGS window_test.cpp cases REGEX "^TEST_F\\(WindowTest, [A-Za-z0-9_]+\\)")
file(STRINGS window_test.cpp all_cases REGEX "TEST_F\\(")
if(NOT cases STREQUAL all_cases)
  message(FATAL_ERROR "tests/window/window_test.cpp: write each case as `TEST_F(WindowTest, Name) {` at the start of a line, so that it gets its ctest entry")
endif()
set(display 200)
foreach(line IN LISTS cases)
  string(REGEX REPLACE "^TEST_F\\(WindowTest, ([A-Za-z0-9_]+)\\).*" "\\1" case "${line}")
  # 1280x800 so the whole window lies on the screen (pixels off screen cannot be read back).
  add_test(NAME WindowTest.${case}
           COMMAND xvfb-run -a -n ${display} -s "-screen 0 1280x800x24" $<TARGET_FILE:test_window> --gtest_filter=WindowTest.${case})
  set_tests_properties(WindowTest.${case} PROPERTIES LABELS window TIMEOUT 120 SKIP_REGULAR_EXPRESSION "${SF_GTEST_SKIPPED}")
  math(EXPR display "${display} + 1")
endforeach()

# --screenshot as a user runs it: the chapter programs, each in its own window on the same
# virtual display, write the whole window (field and panel); the test decodes the PNGs.
add_executable(test_window_screenshot screenshot_test.cpp)
target_link_libraries(test_window_screenshot PRIVATE sf_test_support)
add_dependencies(test_window_screenshot ch00_hello_grid ch01_advection ch02_density_pressure ch04_splatting ch05_pic_flip_liquid
                 ch06_shallow_water ch07_obstacles)
add_test(NAME window.screenshot COMMAND xvfb-run -a -n ${display} -s "-screen 0 1280x800x24" $<TARGET_FILE:test_window_screenshot>)
set_tests_properties(window.screenshot PROPERTIES LABELS window TIMEOUT 120 SKIP_REGULAR_EXPRESSION "${SF_GTEST_SKIPPED}")

# Every chapter's default window run moves: the program started with no flag at all, its screen
# read twice 10 s apart from the file Xvfb keeps it in (-fbdir). One entry per chapter, each on
# its own display and screen file; the screen is the window's size, and -br makes the root
# window black where nothing is drawn.
add_executable(test_window_motion motion_test.cpp)
target_link_libraries(test_window_motion PRIVATE sf_test_support)
set(motion_programs ch00_hello_grid ch01_advection ch02_density_pressure ch03_one_pass_smoke ch04_splatting ch05_pic_flip_liquid
                    ch06_shallow_water ch07_obstacles)
add_dependencies(test_window_motion ${motion_programs})
foreach(program IN LISTS motion_programs)
  math(EXPR display "${display} + 1")
  set(screen_dir ${CMAKE_CURRENT_BINARY_DIR}/motion_screen_${program})
  file(MAKE_DIRECTORY ${screen_dir})
  add_test(NAME window.motion.${program}
           COMMAND xvfb-run -a -n ${display} -s "-screen 0 1280x800x24 -br -fbdir ${screen_dir}"
                   $<TARGET_FILE:test_window_motion> --gtest_filter=EveryChapter/Motion.*/${program})
  set_tests_properties(window.motion.${program} PROPERTIES LABELS window TIMEOUT 120 ENVIRONMENT "SF_XVFB_SCREEN=${screen_dir}/Xvfb_screen0"
                       SKIP_REGULAR_EXPRESSION "${SF_GTEST_SKIPPED}")
endforeach()

# The real-time pace (pace_test.cpp): its own binary on chapter 02's gas, one entry per case
# (read from the source as above), each on its own display.
add_executable(test_window_pace pace_test.cpp)
target_link_libraries(test_window_pace PRIVATE ch02 GTest::gtest)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS pace_test.cpp)
file(STRINGS pace_test.cpp pace_cases REGEX "^TEST_F\\(PaceTest, [A-Za-z0-9_]+\\)")
foreach(line IN LISTS pace_cases)
  string(REGEX REPLACE "^TEST_F\\(PaceTest, ([A-Za-z0-9_]+)\\).*" "\\1" case "${line}")
  math(EXPR display "${display} + 1")
  add_test(NAME PaceTest.${case}
           COMMAND xvfb-run -a -n ${display} -s "-screen 0 1280x800x24" $<TARGET_FILE:test_window_pace> --gtest_filter=PaceTest.${case})
  set_tests_properties(PaceTest.${case} PROPERTIES LABELS window TIMEOUT 120 SKIP_REGULAR_EXPRESSION "${SF_GTEST_SKIPPED}")
endforeach()

# Each chapter's look (looks_test.cpp): its window's default picture against a diagnostic view
# of the same run, one entry per row of the table, each on its own display.
add_executable(test_window_looks looks_test.cpp)
target_link_libraries(test_window_looks PRIVATE sf_test_support)
add_dependencies(test_window_looks ch03_one_pass_smoke ch05_pic_flip_liquid ch06_shallow_water ch07_obstacles)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS looks_test.cpp)
file(STRINGS looks_test.cpp look_rows REGEX "^ *LookRun{\"[a-z0-9_]+\"")
foreach(line IN LISTS look_rows)
  string(REGEX REPLACE "^ *LookRun{\"([a-z0-9_]+)\".*" "\\1" look "${line}")
  math(EXPR display "${display} + 1")
  add_test(NAME window.look.${look}
           COMMAND xvfb-run -a -n ${display} -s "-screen 0 1280x800x24" $<TARGET_FILE:test_window_looks> --gtest_filter=EveryLook/Look.*/${look})
  set_tests_properties(window.look.${look} PROPERTIES LABELS window TIMEOUT 120 SKIP_REGULAR_EXPRESSION "${SF_GTEST_SKIPPED}")
endforeach()

# One ctest entry per `TEST_F(SUITE, Case)` of a window test binary's source (read from the
# source, as above, CMake reconfiguring when it changes), named SUITE.Case, each on its own
# display numbered up from FIRST_DISPLAY, under the labels window and EXTRA_LABELS.
function(add_window_cases binary source suite first_display extra_labels)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${source})
  file(STRINGS ${source} cases REGEX "^TEST_F\\(${suite}, [A-Za-z0-9_]+\\)")
  set(display ${first_display})
  foreach(line IN LISTS cases)
    string(REGEX REPLACE "^TEST_F\\(${suite}, ([A-Za-z0-9_]+)\\).*" "\\1" case "${line}")
    math(EXPR display "${display} + 1")
    add_test(NAME ${suite}.${case}
             COMMAND xvfb-run -a -n ${display} -s "-screen 0 1280x800x24" $<TARGET_FILE:${binary}> --gtest_filter=${suite}.${case})
    set_tests_properties(${suite}.${case} PROPERTIES LABELS "window;${extra_labels}" TIMEOUT 120
                         SKIP_REGULAR_EXPRESSION "${SF_GTEST_SKIPPED}")
  endforeach()
endfunction()

# Chapter 10 in the window (scenes_test.cpp): the memory line and an effect's checkbox, the scene
# file's hot reload; its own binary and displays from 420.
add_executable(test_window_scenes scenes_test.cpp)
target_link_libraries(test_window_scenes PRIVATE ch10 GTest::gtest)
target_include_directories(test_window_scenes PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)  # support/live_scene.h (header-only)
add_window_cases(test_window_scenes scenes_test.cpp ScenesWindow 420 ch10)

# Chapter 08's liquid in the window (going_3d_test.cpp): a drag pressed on the stone moves it, one
# pressed elsewhere turns the camera; its own binary and displays from 440.
add_executable(test_window_going_3d going_3d_test.cpp)
target_link_libraries(test_window_going_3d PRIVATE ch08 GTest::gtest)
add_window_cases(test_window_going_3d going_3d_test.cpp Liquid3DWindow 440 ch08)
