# Chapter 00: the solver and its CPU twin as a library (tests and later chapters link it),
# and the program.
add_library(ch00 STATIC hello_grid.cpp diffusion_cpu.cpp)
target_include_directories(ch00 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ch00 PUBLIC sf_app)

add_executable(ch00_hello_grid main.cpp)
target_link_libraries(ch00_hello_grid PRIVATE ch00)

# Its benchmark: the diffusion pass against a plain copy (./course bench 00).
add_executable(bench00_hello_grid bench.cpp)
target_link_libraries(bench00_hello_grid PRIVATE ch00)
