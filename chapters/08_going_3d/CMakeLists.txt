# Chapter 08: going 3D. Chapter 03's one-pass smoke and chapter 05's liquid on 3D grids, drawn by
# ray casting and smoothed by FXAA. Each part of the chapter keeps its own section below.

# ---- render: the orbit camera, the ray caster (smoke and liquid), FXAA, and their CPU twins ----

# ---- splat: chapter 04's splats in 3D (layered rasterizer and compute atomics) and their twins ----

# ---- solvers and program: the 3D volume passes, smoke_3d (and later liquid_3d), main.cpp, bench ----
