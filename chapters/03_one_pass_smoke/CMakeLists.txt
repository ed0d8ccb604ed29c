# Chapter 03: the one-pass solver, its effects, their CPU twins and its scenes as a library (tests,
# the benchmark and later chapters link it), and the program.
add_library(ch03 STATIC one_pass_smoke.cpp one_pass_cpu.cpp smoke_effects.cpp smoke_look.cpp one_pass_ablations.cpp)
target_include_directories(ch03 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ch03 PUBLIC ch02)  # chapter 02's split passes, its equation of state and CPU twins
target_sources(ch03 PRIVATE smoke_effects_cpu.cpp)  # the effects' CPU twins (effects helper)

add_executable(ch03_one_pass_smoke main.cpp)
target_link_libraries(ch03_one_pass_smoke PRIVATE ch03)

# ---- physics helper: the benchmark (./course bench 03): one pass against split passes and Jacobi,
# the copy and stencil-5 yardsticks, fp16 against fp32, the cost of each effect, the smoke scene.
add_executable(bench03_one_pass_smoke bench.cpp)
target_link_libraries(bench03_one_pass_smoke PRIVATE ch03 ch00)  # ch00: its five-point diffusion pass is the stencil-5 row
