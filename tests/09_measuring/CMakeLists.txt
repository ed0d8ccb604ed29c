# Chapter 09's tests (label ch09).

# ---- twin: the CPU twin against independent answers (no GL) ----
# A label of its own (ch09_twin, in -L ch09 too), so that the mutants made alike in a pass and the twin,
# which only these answers can see, run these tests alone.
sf_add_test(test_09_twin LABELS ch09_twin SOURCES twin_test.cpp LIBS ch09)

# ---- core: the GPU passes against the twin, the program's solvers and refusals ----
# llvmpipe with one thread (LP_NUM_THREADS=1, DESIGN.md section 4): the count pass's atomic adds
# then hand out the ranks in the particles' order, as the twin's loop does, so that the density
# and force sums run in the same order and the forty steps compare to rounding; with several
# threads the order, and so each sum's last bits, changes from run to run, and the walls' stiff
# push amplifies a position's last bits into the accelerations.
add_executable(test_09_wcsph wcsph_test.cpp)
target_link_libraries(test_09_wcsph PRIVATE sf_test_support ch09)
gtest_discover_tests(test_09_wcsph PROPERTIES LABELS ch09 ENVIRONMENT LP_NUM_THREADS=1 SKIP_REGULAR_EXPRESSION "${SF_GTEST_SKIPPED}"
                     DISCOVERY_TIMEOUT 60)
add_dependencies(test_09_wcsph ch09_measuring)  # the program's tests run it

# The dam break measured from outside the program, by chapter 05's script: dam_break_small with
# solver = wcsph dumped at two of Martin & Moyce's times (T = 0.832 and 2.547: t = T / sqrt(2 g / a)),
# its front read from particles_x.npy against their table. --tolerance: 10 %, chapter 05's.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(ch09_front_runs "")
set(ch09_front_dumps "")
foreach(t IN ITEMS 0.0939 0.2875)
  set(dump ${CMAKE_CURRENT_BINARY_DIR}/dam_break_front_${t})
  string(APPEND ch09_front_runs "rm -rf '${dump}' && '$<TARGET_FILE:ch09_measuring>' --headless --scene '${PROJECT_SOURCE_DIR}/chapters/09_measuring/scenes/dam_break_small.toml' --set solver=wcsph --until ${t} --dump '${dump}' >/dev/null && ")
  list(APPEND ch09_front_dumps "'${dump}'")
endforeach()
list(JOIN ch09_front_dumps " " ch09_front_dumps)
add_test(NAME ch09.dam_break_front_martin_moyce
  COMMAND bash -c "${ch09_front_runs}'${Python3_EXECUTABLE}' '${PROJECT_SOURCE_DIR}/tests/05_pic_flip_liquid/dam_break_front.py' --a 0.25 --tolerance 0.1 --table '${PROJECT_SOURCE_DIR}/book/reference/validation.md' ${ch09_front_dumps}")
set_tests_properties(ch09.dam_break_front_martin_moyce PROPERTIES LABELS ch09 TIMEOUT 300)


# ---- the benchmark's quick run: its rows and columns, never its times ----
sf_add_test(test_09_bench LABELS ch09 SOURCES bench_smoke_test.cpp LIBS ch09)
add_dependencies(test_09_bench bench09_measuring)  # the smoke test runs the benchmark

# ---- the program's describe and pictures: what runs is what --describe names; each display draws its own ----
add_executable(test_09_describe_display describe_display_test.cpp)
target_link_libraries(test_09_describe_display PRIVATE sf_test_support)
gtest_discover_tests(test_09_describe_display PROPERTIES LABELS ch09 SKIP_REGULAR_EXPRESSION "${SF_GTEST_SKIPPED}" DISCOVERY_TIMEOUT 60)
add_dependencies(test_09_describe_display ch09_measuring)  # its tests run the program
