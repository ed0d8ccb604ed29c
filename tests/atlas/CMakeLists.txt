# The accuracy-versus-time atlas (tools/atlas, ./course atlas): label `atlas`.
#   atlas.quick      runs the quick atlas on this build's benchmarks (or, when the book build has
#                    just run it for reference/atlas.md, gathers that run's rows again: see below)
#                    and checks what it wrote: every case and method, positive finite costs and
#                    errors, the error falling with the resolution where theory says it must, the
#                    cost recomputed from the benchmarks' own rows, the Pareto table against a
#                    brute-force front, the plots naming the machine (test_atlas.py)
#   atlas.units      the Pareto selection and the cost on made-up rows, ties included: seconds
#                    (also label atlas-units: the mutants of tests/atlas/mutants.toml run it alone)
# The wrapper build/bin/atlas runs the tool on the programs beside it: the book's reference page
# reference/atlas.md is made from its --quick --csv.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(atlas_test ${CMAKE_CURRENT_SOURCE_DIR}/test_atlas.py)
# The benchmarks are on the command line (not only their folder), so a tool that builds a test's
# programs by the names in its command (tools/mutants) builds them.
add_test(NAME atlas.quick COMMAND ${Python3_EXECUTABLE} ${atlas_test} quick --bin ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
         --book-raw ${CMAKE_BINARY_DIR}/book-test/data/atlas-raw
         --needs $<TARGET_FILE:bench01_advection> $<TARGET_FILE:bench02_density_pressure> $<TARGET_FILE:bench03_one_pass_smoke>
         $<TARGET_FILE:bench05_pic_flip_liquid> $<TARGET_FILE:bench06_shallow_water>)
# The quick atlas runs once in ./course test: book.builds (book/CMakeLists.txt) runs it for the
# book's reference/atlas.md, and atlas.quick, ordered after it (DEPENDS orders without pulling the
# book in: ctest -L atlas alone runs the atlas itself), checks that run's rows, gathered again,
# when they are newer than the benchmarks, shaders and scenes (test_atlas.py --book-raw).
set_tests_properties(atlas.quick PROPERTIES LABELS "atlas" TIMEOUT 600 DEPENDS book.builds)
add_test(NAME atlas.units COMMAND ${Python3_EXECUTABLE} ${atlas_test} units)
set_tests_properties(atlas.units PROPERTIES LABELS "atlas;atlas-units" TIMEOUT 60)

file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/atlas
     "#!/bin/sh\n# The accuracy-versus-time atlas on the programs beside this script (tools/atlas).\n"
     "exec '${Python3_EXECUTABLE}' \"\${SF_ROOT:-${PROJECT_SOURCE_DIR}}/tools/atlas\" --bin \"$(dirname \"$0\")\" \"$@\"\n")
file(COPY ${CMAKE_CURRENT_BINARY_DIR}/atlas DESTINATION ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
     FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
