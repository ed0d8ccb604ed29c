# Chapter 07: obstacles as signed distance functions, for chapter 03's smoke and chapter 05's
# liquid. The library holds the shapes and their CPU twins (obstacles_cpu), the GPU field and
# boundary passes (obstacle_field), the obstacle effect in both solvers (obstacles) and the wake's
# measurement (wake); it links chapter 03 and chapter 05 (and through them 01, 02, 04).
add_library(ch07 STATIC obstacles_cpu.cpp obstacle_field.cpp obstacles.cpp wake.cpp)
target_include_directories(ch07 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ch07 PUBLIC ch03 ch05)

add_executable(ch07_obstacles main.cpp)
target_link_libraries(ch07_obstacles PRIVATE ch07)

# Its benchmark: the cost of obstacles by kind and gradient, for smoke and liquid (./course bench 07).
add_executable(bench07_obstacles bench.cpp)
target_link_libraries(bench07_obstacles PRIVATE ch07)
