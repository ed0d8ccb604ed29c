# Chapter 08: going 3D. Chapter 03's one-pass smoke and chapter 05's liquid on 3D grids, drawn by
# ray casting and smoothed by FXAA. Each part of the chapter keeps its own section below.

# ---- render: the orbit camera, the ray caster (smoke and liquid), FXAA, and their CPU twins ----

# ---- splat: chapter 04's splats in 3D (layered rasterizer and compute atomics) and their twins ----
# The 3D splatter, its CPU twin and its benchmark rows (the chapter's bench calls them), and the
# 3D grid-to-particle transfer (PIC/FLIP) with its twin.
add_library(ch08_splat STATIC splat_3d.cpp splat_3d_cpu.cpp splat_3d_bench.cpp transfer_3d.cpp)
target_include_directories(ch08_splat PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ch08_splat PUBLIC ch04)  # chapter 04's kernels, parameters and methods

# ---- solvers and program: the 3D volume passes, smoke_3d (and later liquid_3d), main.cpp, bench ----
