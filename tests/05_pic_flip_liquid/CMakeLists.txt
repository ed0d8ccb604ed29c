# Chapter 05's tests (label ch05). Each part of the chapter appends its own lines in its section.

# ---- twin: the CPU twins against independent answers (no GL) ----
sf_add_test(test_05_twin LABELS ch05 SOURCES twin_test.cpp LIBS ch05)

# ---- core: GPU passes against their CPU twins, the program's bad input ----
sf_add_test(test_05_pic_flip LABELS ch05 SOURCES pic_flip_test.cpp LIBS ch05)
sf_add_test(test_05_cli LABELS ch05 SOURCES cli_test.cpp LIBS ch05)
add_dependencies(test_05_cli ch05_pic_flip_liquid)  # the CLI tests run the program

# ---- the look: display = look's PNGs (not blank, display-only, the pool's surface line, the shading) ----
# A label of its own (ch05_look, in -L ch05 too), so that its mutants run these tests alone.
sf_add_test(test_05_look LABELS ch05_look SOURCES look_test.cpp LIBS ch05)
add_dependencies(test_05_look ch05_pic_flip_liquid)

# ---- physics: the independent answers, hard cases, the dam break against Martin & Moyce ----
sf_add_test(test_05_physics LABELS ch05 SOURCES physics_test.cpp dt_limits_test.cpp LIBS ch05)

# The dam break measured from outside the program: dam_break_small dumped at two of Martin &
# Moyce's times (T = 0.832 and 2.547: t = T / sqrt(2 g / a)), its particles' front read from
# particles_x.npy by a script of the standard library alone, against their table. --a is the
# scene's column width; --tolerance is the C++ test's (physics_test.cpp, DamBreakFront...: why 10 %).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(ch05_front_dumps "")
foreach(t IN ITEMS 0.0939 0.2875)
  set(dump ${CMAKE_CURRENT_BINARY_DIR}/dam_break_front_${t})
  string(APPEND ch05_front_runs "rm -rf '${dump}' && '$<TARGET_FILE:ch05_pic_flip_liquid>' --headless --scene '${PROJECT_SOURCE_DIR}/chapters/05_pic_flip_liquid/scenes/dam_break_small.toml' --until ${t} --dump '${dump}' >/dev/null && ")
  list(APPEND ch05_front_dumps "'${dump}'")
endforeach()
list(JOIN ch05_front_dumps " " ch05_front_dumps)
add_test(NAME ch05.dam_break_front_martin_moyce
  COMMAND bash -c "${ch05_front_runs}'${Python3_EXECUTABLE}' '${CMAKE_CURRENT_SOURCE_DIR}/dam_break_front.py' --a 0.25 --tolerance 0.1 --table '${PROJECT_SOURCE_DIR}/book/reference/validation.md' ${ch05_front_dumps}")
set_tests_properties(ch05.dam_break_front_martin_moyce PROPERTIES LABELS ch05 TIMEOUT 180)

# ---- splatter: the benchmark's quick run ----
sf_add_test(test_05_bench LABELS ch05 SOURCES bench_smoke_test.cpp LIBS ch05)
add_dependencies(test_05_bench bench05_pic_flip_liquid)  # the smoke test runs the benchmark

# ---- the read budget: each pass's declared reads (texels and buffer values, a cell and a
# particle) against a count from the shaders it runs ----
# A label of its own (ch05_reads, in -L ch05 too), so that its mutants run these tests alone.
sf_add_test(test_05_read_budget LABELS ch05_reads SOURCES read_count_test.cpp LIBS ch05)
