# Chapter 03's tests (label ch03). Each part of the chapter appends its own lines in its section.

# ---- effects: each effect's passes against their CPU twins and their independent answers ----
sf_add_test(test_03_effects LABELS ch03 SOURCES effects_test.cpp LIBS ch03)

# ---- the one pass (core) ----
sf_add_test(test_03_one_pass LABELS ch03 SOURCES one_pass_test.cpp LIBS ch03)
