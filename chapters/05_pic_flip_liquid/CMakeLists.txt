# Chapter 05: the liquid's solver and its CPU twins as a library (tests, the benchmark and the
# later liquid chapters link it), and the program. The target graph is the syllabus: it links
# chapter 02 (pressure, walls, projection) and chapter 04 (the splat, seeding).
add_library(ch05 STATIC pic_flip.cpp pic_flip_cpu.cpp)
target_include_directories(ch05 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ch05 PUBLIC ch02 ch04)

add_executable(ch05_pic_flip_liquid main.cpp)
target_link_libraries(ch05_pic_flip_liquid PRIVATE ch05)

# Its benchmark: steps per second of the 65k dam break, by pass and splat method (./course bench 05).
add_executable(bench05_pic_flip_liquid bench.cpp)
target_link_libraries(bench05_pic_flip_liquid PRIVATE ch05)
