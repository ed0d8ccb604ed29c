# Chapter 08: going 3D. Chapter 03's one-pass smoke and chapter 05's liquid on 3D grids, drawn by
# ray casting and smoothed by FXAA. Each part of the chapter keeps its own section below.

# ---- render: the orbit camera, the ray caster (smoke and liquid), FXAA, and their CPU twins ----
# ch08_render draws any 3D gl::Field; it knows no solver. render_bench.cpp holds the rows the
# chapter's bench adds for the pictures (the ray caster against its steps, FXAA).
add_library(ch08_render STATIC camera.cpp ray_caster.cpp ray_caster_cpu.cpp fxaa.cpp render_bench.cpp)
target_include_directories(ch08_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ch08_render PUBLIC sf_app)
# Until the solvers' section makes the chapter's library ch08 (which links ch08_render), exercise
# 08.1's check (exercises/CMakeLists.txt links each chapter's checks with chNN) gets ch08_render
# under that name: decided at the end of this file, after every section has run, so that it never
# stands in for the real one. The lead removes it once ch08 exists.
function(going3d_render_stands_in_for_ch08)
  if(NOT TARGET ch08)
    add_library(ch08 INTERFACE)
    target_link_libraries(ch08 INTERFACE ch08_render)
  endif()
endfunction()
if(CMAKE_VERSION VERSION_GREATER_EQUAL 3.19)
  cmake_language(DEFER CALL going3d_render_stands_in_for_ch08)
endif()

# ---- splat: chapter 04's splats in 3D (layered rasterizer and compute atomics) and their twins ----

# ---- solvers and program: the 3D volume passes, smoke_3d (and later liquid_3d), main.cpp, bench ----
