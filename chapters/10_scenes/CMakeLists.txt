# Chapter 10: scenes. The library holds the solver dispatch (scenes: a scene's `solver` -> the
# chapter whose solver runs) and the wind, an effect for chapter 03's smoke (exercise 10.1). It
# links every solver's chapter: 02's gas, 07's smoke and liquid with obstacles (and through it
# 03, 05), 06's shallow water and 08's 3D smoke and liquid.
add_library(ch10 STATIC scenes.cpp wind.cpp)
target_include_directories(ch10 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ch10 PUBLIC ch02 ch06 ch07 ch08)

add_executable(ch10_scenes main.cpp)
target_link_libraries(ch10_scenes PRIVATE ch10)

# Its benchmark: every gallery scene's ms per step split by effect, and its texture bytes (./course bench 10).
add_executable(bench10_scenes bench.cpp)
target_link_libraries(bench10_scenes PRIVATE ch10)
