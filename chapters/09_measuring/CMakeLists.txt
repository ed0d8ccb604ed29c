# Chapter 09: the WCSPH solver and its CPU twin as a library (tests and the benchmark link it),
# and the program. It links chapter 05 (the PIC/FLIP liquid it is measured against, and the
# dam break's front).
add_library(ch09 STATIC measuring.cpp wcsph.cpp wcsph_cpu.cpp)
target_include_directories(ch09 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ch09 PUBLIC ch05)

add_executable(ch09_measuring main.cpp)
target_link_libraries(ch09_measuring PRIVATE ch09)

# Its benchmark: per-pass times of the WCSPH, and the dam break per simulated second beside
# chapter 05's liquid (./course bench 09).
add_executable(bench09_measuring bench.cpp)
target_link_libraries(bench09_measuring PRIVATE ch09)
