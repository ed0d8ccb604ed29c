# Chapter 03's tests (label ch03). Each part of the chapter appends its own lines in its section.

# ---- effects: each effect's passes against their CPU twins and their independent answers ----
sf_add_test(test_03_effects LABELS ch03 SOURCES effects_test.cpp LIBS ch03)

# ---- the one pass (core) ----
sf_add_test(test_03_one_pass LABELS ch03 SOURCES one_pass_test.cpp LIBS ch03)

# ---- the read budget: each pass's declared texels a cell against a count from its shaders ----
sf_add_test(test_03_read_budget LABELS ch03 SOURCES read_count_test.cpp LIBS ch03)

# ---- physics helper: the independent answers and hard cases (test_03_physics); the program's bad
# input, --describe, a headless run, and the benchmark's quick run (test_03_cli)
sf_add_test(test_03_physics LABELS ch03 SOURCES physics_test.cpp dt_limits_test.cpp LIBS ch03)
sf_add_test(test_03_cli LABELS ch03 SOURCES cli_test.cpp bench_smoke_test.cpp LIBS ch03)
add_dependencies(test_03_cli ch03_one_pass_smoke bench03_one_pass_smoke)  # these tests run the programs

# ---- the look (smoke_look.h): the default picture, its passes, the flame's ramp and the light ----
sf_add_test(test_03_look LABELS ch03 SOURCES look_test.cpp LIBS ch03)
add_dependencies(test_03_look ch03_one_pass_smoke)  # it runs the program
