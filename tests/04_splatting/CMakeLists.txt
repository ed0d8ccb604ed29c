sf_add_test(test_04_splatting LABELS ch04 SOURCES splat_test.cpp cli_test.cpp LIBS ch04)
add_dependencies(test_04_splatting ch04_splatting)  # the CLI tests run the program
