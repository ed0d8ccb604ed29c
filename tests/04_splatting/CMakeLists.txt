sf_add_test(test_04_splatting LABELS ch04 SOURCES splat_test.cpp cli_test.cpp cpu_loop_test.cpp mass_test.cpp move_test.cpp LIBS ch04)
add_dependencies(test_04_splatting ch04_splatting)  # the CLI tests run the program

# The independent answers (physics_test.cpp) and the benchmark's smoke test, in a binary of their own.
sf_add_test(test_04_physics LABELS ch04 SOURCES physics_test.cpp bench_smoke_test.cpp LIBS ch04)
add_dependencies(test_04_physics bench04_splatting)  # the smoke test runs the benchmark

# The check from outside the program: a --dump of a run splatted again in Python (standard
# library only) from the paper's formulas, and compared with the density, weight and velocity the
# program dumped. Zalesak's particles after 3 steps of the rotation at 64^2, by the rasterizer
# and by the gather with the paper's kernel, and by fixed-point atomics with the cubic spline. --guard is
# splatting::kWeightGuard (splatting_cpu.h).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(variant IN ITEMS "rasterizer;exponential;rasterizer;auto" "atomics-fixed;cubic;atomics;fixed" "gather;exponential;gather;auto")
  list(GET variant 0 label)
  list(GET variant 1 kernel)
  list(GET variant 2 method)
  list(GET variant 3 atomics)
  set(dump ${CMAKE_CURRENT_BINARY_DIR}/independent_splat_${label})
  add_test(NAME ch04.independent_splat_${label}
    COMMAND bash -c "rm -rf '${dump}' && '$<TARGET_FILE:ch04_splatting>' --headless --scene '${PROJECT_SOURCE_DIR}/chapters/04_splatting/scenes/zalesak.toml' --set resolution=64 --set mass=0.7 --set kernel=${kernel} --set method=${method} --set atomics=${atomics} --steps 3 --dump '${dump}' >/dev/null && '${Python3_EXECUTABLE}' '${CMAKE_CURRENT_SOURCE_DIR}/independent_splat.py' '${dump}' --guard 1e-3")
  set_tests_properties(ch04.independent_splat_${label} PROPERTIES LABELS ch04 TIMEOUT 120)
endforeach()

# The read budget: each pass's declared reads (texels and buffer values, a cell and a particle)
# against a count from the shaders it runs, for every splat method.
# A label of its own (ch04_reads, in -L ch04 too), so that its mutants run these tests alone.
sf_add_test(test_04_read_budget LABELS ch04_reads SOURCES read_count_test.cpp LIBS ch04)
