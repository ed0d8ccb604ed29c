# Chapter 08's tests (label ch08). Each part of the chapter appends its own lines in its section.

# ---- render: camera, ray caster and FXAA against their twins and closed forms ----
# (built in render_tests/, whose folder adds the label ch08_render that the render's mutants run)
add_subdirectory(render_tests)

# ---- splat: the 3D splats against their twin and the kernel's 3D integral ----
sf_add_test(test_08_splat LABELS ch08 SOURCES splat_test.cpp splat_bench_test.cpp splat_transfer_test.cpp LIBS ch08_splat)

# ---- solvers and program: volume passes, smoke_3d against its twin, pulse, vortex decay, mass, CLI ----
sf_add_test(test_08_smoke_twin LABELS ch08 SOURCES smoke_twin_test.cpp LIBS ch08)
sf_add_test(test_08_smoke_physics LABELS ch08 SOURCES smoke_physics_test.cpp LIBS ch08)
sf_add_test(test_08_smoke_cli LABELS ch08 SOURCES smoke_cli_test.cpp LIBS ch08)
add_dependencies(test_08_smoke_cli ch08_going_3d bench08_going_3d)  # these tests run the programs
# Each volume and particle pass's declared reads against the independent counter (both solvers):
# a label of its own (ch08_reads, in -L ch08 too), so that its mutants run these tests alone.
sf_add_test(test_08_read_budget LABELS ch08_reads SOURCES read_budget_test.cpp LIBS ch08)

# ---- liquid: liquid_3d against its twin, rest, free fall, hard cases, obstacles, CLI ----
# (built in liquid_tests/, whose folder adds the label ch08_liquid that the liquid's mutants run)
add_subdirectory(liquid_tests)
