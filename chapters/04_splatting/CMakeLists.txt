# Chapter 04: the solver, the CPU twins and the seeding as a library (tests, the benchmark and
# the liquid of chapter 05 link it), and the program.
add_library(ch04 STATIC cpu_loop.cpp splatter.cpp splatting.cpp splatting_cpu.cpp)
target_include_directories(ch04 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ch04 PUBLIC ch01)  # chapter 01's flows, velocity pass and scene shapes

add_executable(ch04_splatting main.cpp)
target_link_libraries(ch04_splatting PRIVATE ch04)

# Its benchmark: what a splat costs, each method against radius and particle count (./course bench 04).
add_executable(bench04_splatting bench.cpp)
target_link_libraries(bench04_splatting PRIVATE ch04)
