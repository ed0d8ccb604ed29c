sf_add_test(test_00_hello_grid LABELS ch00 SOURCES hello_grid_test.cpp physics_test.cpp cli_test.cpp bench_smoke_test.cpp LIBS ch00)
add_dependencies(test_00_hello_grid ch00_hello_grid bench00_hello_grid)  # these tests run the programs
