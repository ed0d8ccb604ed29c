sf_add_test(test_01_advection LABELS ch01 SOURCES advection_test.cpp physics_test.cpp cli_test.cpp bench_smoke_test.cpp LIBS ch01)
add_dependencies(test_01_advection ch01_advection bench01_advection)  # these tests run the programs

# ---- the read budget: each pass's declared texels a cell against a count from its shaders ----
sf_add_test(test_01_read_budget LABELS ch01 SOURCES read_count_test.cpp LIBS ch01)
