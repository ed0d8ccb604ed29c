# Chapter 03's suites (ctest -L ch03). Each helper appends its own line below its own header.

# ---- the one pass (core) ----
sf_add_test(test_03_one_pass LABELS ch03 SOURCES one_pass_test.cpp LIBS ch03)
