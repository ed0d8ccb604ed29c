# Chapter 10's tests (label ch10).

# ---- the mechanism: which effect made which field (app::Effect, Step), conflicts, named needs ----
sf_add_test(test_10_effects LABELS ch10 SOURCES effects_fields_test.cpp LIBS ch10)

# ---- the gallery: each scene builds exactly what it names, and runs 50 steps finite ----
sf_add_test(test_10_gallery LABELS ch10 SOURCES gallery_test.cpp LIBS ch10)

# ---- the program: the solver dispatch, describe, bad scenes at their line ----
sf_add_test(test_10_cli LABELS ch10 SOURCES cli_test.cpp LIBS ch10)
add_dependencies(test_10_cli ch10_scenes)  # these tests run the program

# ---- live: unticking an effect frees its fields; the scene file's hot reload ----
sf_add_test(test_10_live LABELS ch10 SOURCES live_test.cpp LIBS ch10)
