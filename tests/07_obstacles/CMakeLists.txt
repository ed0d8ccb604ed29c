# Chapter 07's tests (label ch07). Each part of the chapter appends its own lines in its section.

# ---- twin: the shapes' distances, gradients, the scene reader, the transforms, the twins (no GL) ----
sf_add_test(test_07_twin LABELS ch07 SOURCES twin_test.cpp LIBS ch07)

# ---- field: the GPU obstacle field, jump flood and boundary passes against their CPU twins ----
sf_add_test(test_07_field LABELS ch07 SOURCES field_test.cpp mask_gradient_test.cpp LIBS ch07)

# ---- solvers: the effect in both fluids (what is built and what is not), the program's bad input ----
sf_add_test(test_07_obstacles LABELS ch07 SOURCES obstacles_test.cpp LIBS ch07)
sf_add_test(test_07_cli LABELS ch07 SOURCES cli_test.cpp LIBS ch07)
add_dependencies(test_07_cli ch07_obstacles)  # the CLI tests run the program

# ---- the picture: obstacles shaded by their normal in both fluids, the liquid's contact line ----
# A label of its own (ch07_look, in -L ch07 too), so that its mutants run these tests alone.
sf_add_test(test_07_look LABELS ch07_look SOURCES look_test.cpp LIBS ch07)
add_dependencies(test_07_look ch07_obstacles)

# ---- physics: no smoke or particle inside, rest stays at rest, mass kept, moving and thin obstacles ----
sf_add_test(test_07_physics LABELS ch07 SOURCES physics_test.cpp LIBS ch07)

# No particle inside an obstacle, checked from outside the program (the issue's check):
# no_particle_inside.py runs ch07 headless on the paddle and terrain scenes' small versions with
# --dump, reads particles_x.npy and the scene's [[obstacle]] tables itself and decides with its
# own distance of each shape (the box on its path at the dump's t, the terrain's polyline) that
# no particle's centre is inside. The second test proves the check bites: the same scenes with
# the effect off (--set obstacles=false: nothing keeps the liquid out, the seeding included) must
# have particles inside, and --expect-inside succeeds only when it finds them.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(ch07_inside_check "'${Python3_EXECUTABLE}' '${CMAKE_CURRENT_SOURCE_DIR}/no_particle_inside.py' --program '$<TARGET_FILE:ch07_obstacles>'")
set(ch07_scenes "${PROJECT_SOURCE_DIR}/chapters/07_obstacles/scenes")
set(ch07_inside_runs "rc=0; ")
set(ch07_bites_runs "rc=0; ")
# The times: the paddle at t = 0.15 s has swept 0.12 of its travel (6 cells) at its full speed (0.8
# domain/s); the terrain's dam has fallen onto the slope by 0.1 s and runs down it until 0.4 s.
# With the effect off, the paddle's seeding fills the box at once (0.05 s is enough) and the dam
# falls into the terrain by 0.25 s.
foreach(run IN ITEMS "paddle_small;0.15;0.05" "liquid_over_terrain_small;0.4;0.25")
  list(GET run 0 scene)
  list(GET run 1 until)
  list(GET run 2 until_off)
  string(APPEND ch07_inside_runs "${ch07_inside_check} --scene '${ch07_scenes}/${scene}.toml' --until ${until} --work '${CMAKE_CURRENT_BINARY_DIR}/no_particle_inside_${scene}' || rc=1; ")
  string(APPEND ch07_bites_runs "${ch07_inside_check} --scene '${ch07_scenes}/${scene}.toml' --until ${until_off} --set obstacles=false --expect-inside --work '${CMAKE_CURRENT_BINARY_DIR}/particle_inside_${scene}' || rc=1; ")
endforeach()
add_test(NAME ch07.no_particle_inside COMMAND bash -c "${ch07_inside_runs}exit $rc")
add_test(NAME ch07.no_particle_inside_bites COMMAND bash -c "${ch07_bites_runs}exit $rc")
set_tests_properties(ch07.no_particle_inside ch07.no_particle_inside_bites PROPERTIES LABELS ch07 TIMEOUT 120)

# ---- bench: the benchmark's quick run ----
sf_add_test(test_07_bench LABELS ch07 SOURCES bench_smoke_test.cpp LIBS ch07)
add_dependencies(test_07_bench bench07_obstacles)  # the smoke test runs the benchmark
# the wake's frequency and Strouhal number on signals whose frequency is known (no GL)
sf_add_test(test_07_wake LABELS ch07 SOURCES wake_test.cpp LIBS ch07)

# ---- the read budget: each pass's declared reads (texels and buffer values, a cell and a
# particle) against a count from the shaders it runs, in both fluids ----
# A label of its own (ch07_reads, in -L ch07 too), so that its mutants run these tests alone.
sf_add_test(test_07_read_budget LABELS ch07_reads SOURCES read_count_test.cpp LIBS ch07)
