# The window mode for real: a GLFW window with a GLX context on a virtual X display (Xvfb), the
# ImGui panel driven by synthetic input. The binary has its own main: it needs a window context,
# not the shared headless EGL one of sf_test_support.
add_executable(test_window window_test.cpp)
target_link_libraries(test_window PRIVATE ch00 ch01 GTest::gtest)
# 1280x800 so the whole window lies on the screen (pixels off screen cannot be read back).
add_test(NAME window COMMAND xvfb-run -a -s "-screen 0 1280x800x24" $<TARGET_FILE:test_window>)
set_tests_properties(window PROPERTIES LABELS window TIMEOUT 120)

# --screenshot as a user runs it: the chapter programs, each in its own window on the same
# virtual display, write the whole window (field and panel); the test decodes the PNGs.
add_executable(test_window_screenshot screenshot_test.cpp)
target_link_libraries(test_window_screenshot PRIVATE sf_test_support)
add_dependencies(test_window_screenshot ch00_hello_grid ch01_advection)
add_test(NAME window.screenshot COMMAND xvfb-run -a -s "-screen 0 1280x800x24" $<TARGET_FILE:test_window_screenshot>)
set_tests_properties(window.screenshot PROPERTIES LABELS window TIMEOUT 120)
