# Chapter 06's tests (label ch06). Each part of the chapter appends its own lines in its section.

# ---- twin: the CPU twins, the ground, the 1D reference against independent answers (no GL) ----
sf_add_test(test_06_twin LABELS ch06 SOURCES twin_test.cpp LIBS ch06)

# ---- splatter: the splat's per-particle mass is tested in tests/04_splatting ----

# ---- core: GPU passes against their CPU twins, the program's bad input, dumps, display ----
sf_add_test(test_06_shallow_water LABELS ch06 SOURCES shallow_water_test.cpp LIBS ch06)
sf_add_test(test_06_cli LABELS ch06 SOURCES cli_test.cpp LIBS ch06)
add_dependencies(test_06_cli ch06_shallow_water)  # the CLI tests run the program

# ---- physics: lake at rest, volume, wave speed, dam breaks against Ritter and Stoker, hard cases ----
sf_add_test(test_06_physics LABELS ch06 SOURCES physics_test.cpp LIBS ch06)

# The dry-bed dam break measured from outside the program (the issue's check): ritter_dry_bed.py
# writes a dam of its own (h0, x0, g), runs ch06 headless to t with --dump, and compares the
# middle rows of height.npy with Ritter's formula, written out again in the script. Two dams
# unlike the tests' and the scenes' (h0 = 0.1 at x0 = 0.5 under g = 9.81): shallow and short
# under the default gravity, and deep under a weaker gravity; particles, 64^2, particles_across
# 51. Tolerances as the C++ test's (physics_test.cpp, DryDamBreakFollowsRitter: why): L1 / h0
# below 3 cells of 64 (0.047; measured 1.44 cells at both dams), the 1 % front no more than 0.15
# behind Ritter's (measured 0.093 and 0.085) nor a cell ahead.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(ch06_ritter_runs "rc=0; ")
foreach(dam IN ITEMS "0.05;0.3;9.81;0.25" "0.2;0.25;4;0.15")
  list(GET dam 0 h0)
  list(GET dam 1 x0)
  list(GET dam 2 g)
  list(GET dam 3 t)
  string(APPEND ch06_ritter_runs "'${Python3_EXECUTABLE}' '${CMAKE_CURRENT_SOURCE_DIR}/ritter_dry_bed.py' --program '$<TARGET_FILE:ch06_shallow_water>' --h0 ${h0} --x0 ${x0} --gravity ${g} --t ${t} --tolerance 0.047 --front-tolerance 0.15 --work '${CMAKE_CURRENT_BINARY_DIR}/ritter_dry_bed_${h0}_${g}' || rc=1; ")
endforeach()
add_test(NAME ch06.ritter_dry_bed COMMAND bash -c "${ch06_ritter_runs}exit $rc")
set_tests_properties(ch06.ritter_dry_bed PROPERTIES LABELS ch06 TIMEOUT 120)

# ---- bench: the benchmark's quick run ----
sf_add_test(test_06_bench LABELS ch06 SOURCES bench_smoke_test.cpp LIBS ch06)
add_dependencies(test_06_bench bench06_shallow_water)  # the smoke test runs the benchmark

# ---- the read budget: each pass's declared reads (texels and buffer values, a cell and a
# particle) against a count from the shaders it runs, in both variants ----
# A label of its own (ch06_reads, in -L ch06 too), so that its mutants run these tests alone.
sf_add_test(test_06_read_budget LABELS ch06_reads SOURCES read_count_test.cpp LIBS ch06)

# ---- the look: display = look, the water's surface smoothed for display only and shaded (Fresnel,
# absorption by depth); the physics untouched, the picture checked (support/picture_checks.h).
# A label of its own (ch06_look, in -L ch06 too), so that the look's mutants run these tests alone ----
sf_add_test(test_06_look LABELS ch06_look SOURCES look_test.cpp LIBS ch06)
add_dependencies(test_06_look ch06_shallow_water)  # --list-params runs the program
