# ---- physics helper: the independent answers, the hard cases, the program's bad input and the benchmark's smoke run
sf_add_test(test_03_physics LABELS ch03 SOURCES physics_test.cpp LIBS ch03)
add_dependencies(test_03_physics ch03_one_pass_smoke bench03_one_pass_smoke)  # the CLI and bench tests run the programs
