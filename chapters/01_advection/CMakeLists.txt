# Chapter 01: the solver, the flows, the scene shapes and the CPU twins as a library (tests,
# the benchmark and later chapters link it), and the program.
add_library(ch01 STATIC advection.cpp advection_cpu.cpp flows.cpp shapes.cpp)
target_include_directories(ch01 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ch01 PUBLIC ch00)  # chapter 00's brush (paint.frag) and its CPU twin

add_executable(ch01_advection main.cpp)
target_link_libraries(ch01_advection PRIVATE ch01)

# Its benchmark: what accuracy costs, every scheme's time per step and Zalesak error (./course bench 01).
add_executable(bench01_advection bench.cpp)
target_link_libraries(bench01_advection PRIVATE ch01)
