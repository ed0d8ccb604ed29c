# Chapter 05's tests (label ch05). Each part of the chapter appends its own lines in its section.

# ---- twin: the CPU twins against independent answers (no GL) ----
sf_add_test(test_05_twin LABELS ch05 SOURCES twin_test.cpp LIBS ch05)

# ---- core: GPU passes against their CPU twins, the program's bad input ----

# ---- physics: the independent answers, hard cases, the dam break against Martin & Moyce ----

# ---- splatter: the benchmark's quick run ----
