# The framework every chapter links: GL plumbing, the program loop, CPU grids and diagnostics.

add_library(sf_cpu STATIC cpu/grid.cpp cpu/volume.cpp cpu/diagnostics.cpp)
target_include_directories(sf_cpu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sf_cpu PUBLIC Eigen3::Eigen)

add_library(sf_gl STATIC gl/context.cpp gl/shader.cpp gl/field.cpp gl/pass.cpp gl/canvas.cpp gl/paths.cpp gl/particles.cpp gl/volume.cpp)
target_include_directories(sf_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sf_gl PUBLIC sf_cpu PkgConfig::EPOXY glfw)
# Shaders, scenes and exercises are found from the source tree whatever the working directory.
target_compile_definitions(sf_gl PRIVATE SF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_library(sf_app STATIC app/errors.cpp app/text.cpp app/grid_solver.cpp app/params.cpp app/scene.cpp app/effects.cpp app/files.cpp app/picture.cpp app/session.cpp app/realtime.cpp app/pace.cpp app/stiffness.cpp app/run.cpp app/window.cpp app/bench.cpp app/manifest.cpp)
target_include_directories(sf_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sf_app PUBLIC sf_gl tomlplusplus::tomlplusplus CLI11::CLI11 PkgConfig::IMGUI PkgConfig::STB)
