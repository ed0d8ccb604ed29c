# Chapter 09's tests (label ch09).

# ---- twin: the CPU twin against independent answers (no GL) ----
sf_add_test(test_09_twin LABELS ch09 SOURCES twin_test.cpp LIBS ch09)
