# Chapter 05's tests (label ch05). Each part of the chapter appends its own lines in its section.

# ---- twin: the CPU twins against independent answers (no GL) ----
sf_add_test(test_05_twin LABELS ch05 SOURCES twin_test.cpp LIBS ch05)

# ---- core: GPU passes against their CPU twins, the program's bad input ----
sf_add_test(test_05_pic_flip LABELS ch05 SOURCES pic_flip_test.cpp LIBS ch05)
sf_add_test(test_05_cli LABELS ch05 SOURCES cli_test.cpp LIBS ch05)
add_dependencies(test_05_cli ch05_pic_flip_liquid)  # the CLI tests run the program

# ---- physics: the independent answers, hard cases, the dam break against Martin & Moyce ----

# ---- splatter: the benchmark's quick run ----
sf_add_test(test_05_bench LABELS ch05 SOURCES bench_smoke_test.cpp LIBS ch05)
add_dependencies(test_05_bench bench05_pic_flip_liquid)  # the smoke test runs the benchmark
