# Chapter 02: the gas solver, its scenes and the CPU twins as a library (tests, the benchmark and
# later chapters link it), and the program.
add_library(ch02 STATIC density_pressure.cpp density_pressure_cpu.cpp gas_scene.cpp)
target_include_directories(ch02 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ch02 PUBLIC ch01)  # chapter 01's advection of the velocity and its CPU twin

add_executable(ch02_density_pressure main.cpp)
target_link_libraries(ch02_density_pressure PRIVATE ch02)

# Its benchmark: what divergence-free costs, Jacobi iterations against CG, linear against Tait,
# advective against conservative continuity (./course bench 02).
add_executable(bench02_density_pressure bench.cpp)
target_link_libraries(bench02_density_pressure PRIVATE ch02)
