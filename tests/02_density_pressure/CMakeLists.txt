sf_add_test(test_02_density_pressure LABELS ch02 SOURCES density_pressure_test.cpp cli_test.cpp physics_test.cpp bench_smoke_test.cpp balance_test.cpp compressibility_test.cpp LIBS ch02)
add_dependencies(test_02_density_pressure ch02_density_pressure bench02_density_pressure)  # these tests run the programs

# ---- the read budget: each pass's declared texels a cell against a count from its shaders ----
sf_add_test(test_02_read_budget LABELS ch02 SOURCES read_count_test.cpp LIBS ch02)
