# Chapter 08: going 3D. Chapter 03's one-pass smoke and chapter 05's liquid on 3D grids, drawn by
# ray casting and smoothed by FXAA. Each part of the chapter keeps its own section below.

# ---- render: the orbit camera, the ray caster (smoke and liquid), FXAA, and their CPU twins ----
# ch08_render draws any 3D gl::Field; it knows no solver. render_bench.cpp holds the rows the
# chapter's bench adds for the pictures (the ray caster against its steps, FXAA).
add_library(ch08_render STATIC camera.cpp ray_caster.cpp ray_caster_cpu.cpp fxaa.cpp render_bench.cpp)
target_include_directories(ch08_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ch08_render PUBLIC sf_app)

# ---- splat: chapter 04's splats in 3D (layered rasterizer and compute atomics) and their twins ----
# The 3D splatter, its CPU twin and its benchmark rows (the chapter's bench calls them), and the
# 3D grid-to-particle transfer (PIC/FLIP) with its twin.
add_library(ch08_splat STATIC splat_3d.cpp splat_3d_cpu.cpp splat_3d_bench.cpp transfer_3d.cpp)
target_include_directories(ch08_splat PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ch08_splat PUBLIC ch04)  # chapter 04's kernels, parameters and methods

# ---- solvers and program: the 3D volume passes, smoke_3d (and later liquid_3d), main.cpp, bench ----
# The chapter's library (the book's "what this chapter adds"): smoke_3d, its CPU twin and the
# chapter's choice of fluid; it links chapter 03 (and through it 02's equation of state and twins).
add_library(ch08 STATIC volume_view.cpp smoke_3d.cpp smoke_3d_cpu.cpp going_3d.cpp)
target_include_directories(ch08 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ch08 PUBLIC ch03 ch08_render ch08_splat)

add_executable(ch08_going_3d main.cpp)
target_link_libraries(ch08_going_3d PRIVATE ch08)

# Its benchmark (./course bench 08): the 3D smoke's step at 32^3 and 64^3 with 100k particles.
add_executable(bench08_going_3d bench.cpp)
target_link_libraries(bench08_going_3d PRIVATE ch08)

# ---- liquid: liquid_3d (chapter 05's PIC/FLIP liquid in 3D), its CPU twin, the 3D obstacles ----
# The 3D liquid joins the chapter's library: its solver and twin, the terrain and stone as signed
# distances (obstacles_3d*), on the 3D splat and transfer, with chapter 05's forces and chapter 07's
# obstacle density.
target_sources(ch08 PRIVATE liquid_3d.cpp liquid_3d_cpu.cpp obstacles_3d.cpp obstacles_3d_cpu.cpp)
target_link_libraries(ch08 PUBLIC ch05 ch07)  # chapter 05's forces and twins, chapter 07's obstacle density
