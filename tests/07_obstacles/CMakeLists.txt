# Chapter 07's tests (label ch07). Each part of the chapter appends its own lines in its section.

# ---- twin: the shapes' distances, gradients, the scene reader, the transforms, the twins (no GL) ----
sf_add_test(test_07_twin LABELS ch07 SOURCES twin_test.cpp LIBS ch07)

# ---- field: the GPU obstacle field, jump flood and boundary passes against their CPU twins ----
sf_add_test(test_07_field LABELS ch07 SOURCES field_test.cpp LIBS ch07)

# ---- solvers: the effect in both fluids (what is built and what is not), the program's bad input ----
sf_add_test(test_07_obstacles LABELS ch07 SOURCES obstacles_test.cpp LIBS ch07)
sf_add_test(test_07_cli LABELS ch07 SOURCES cli_test.cpp LIBS ch07)
add_dependencies(test_07_cli ch07_obstacles)  # the CLI tests run the program

# ---- physics: no smoke or particle inside, rest stays at rest, mass kept, moving and thin obstacles ----
sf_add_test(test_07_physics LABELS ch07 SOURCES physics_test.cpp LIBS ch07)

# ---- bench: the benchmark's quick run ----
sf_add_test(test_07_bench LABELS ch07 SOURCES bench_smoke_test.cpp LIBS ch07)
add_dependencies(test_07_bench bench07_obstacles)  # the smoke test runs the benchmark
# the wake's frequency and Strouhal number on signals whose frequency is known (no GL)
sf_add_test(test_07_wake LABELS ch07 SOURCES wake_test.cpp LIBS ch07)
