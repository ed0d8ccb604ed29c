# Chapter 05's tests (label ch05). Each part of the chapter appends its own lines in its section.

# ---- twin: the CPU twins against independent answers (no GL) ----

# ---- core: GPU passes against their CPU twins, the program's bad input ----

# ---- physics: the independent answers, hard cases, the dam break against Martin & Moyce ----
sf_add_test(test_05_physics LABELS ch05 SOURCES physics_test.cpp LIBS ch05)

# ---- splatter: the benchmark's quick run ----
