// Chapter 08's 3D splat, the CPU twin: chapter 04's splat (splatting_cpu.h) on an n x n x n
// cpu::Volume, written as plainly as the math; the GPU passes are in splat_3d.h.
//
// Units and places: the domain is the unit cube, dx = 1 / n; cell (i, j, k) has its centre at
// ((i + .5) dx, (j + .5) dx, (k + .5) dx); particles (N x 3 Points) in domain units; r and l in
// cells. A Volume is x fastest (cpu/volume.h), the 3D texture's order.
//
// The kernel is chapter 04's shape f(r, l) (W(0) = 1, zero from r = l) normalised over the
// ball of radius l: W3(r, l) = sigma3 / l^3 f(r, l) in 1 / cells^3, so that its integral over
// space, in cells^3, is 1 (a particle's splat sums to 1 over the cells, wherever it is, less
// the lattice's small error) and the density does not depend on l:
//   exponential   sigma3 = 3 (e - 1) / (8 pi (3e - 8)), from the integral of 4 pi q^2 f(q) over
//                 [0, 1], (8 pi / 3)(3e - 8)/(e - 1) (worked out in splat_3d_cpu.cpp: the paper
//                 normalises nothing; its density is m sum f)
//   cubic spline  sigma3 = 8 / pi: Monaghan's M4 in 3D, 1 / (pi h^3) on support 2h (Monaghan &
//                 Lattanzio 1985, A&A 149, 135; Monaghan 1992, ARA&A 30, 543), here h = l / 2
// The sums, every particle j for every cell i (mass m uniform, as the liquid's particles are):
//   weight    w_i = sum_j W3(r_ij, l)      momentum  p_i = sum_j W3(r_ij, l) u_j  (u, v, w)
//   density   rho_i = m w_i (mass per cell: a uniform fill of ppc particles a cell has rho = m ppc)
//   velocity  u_i = p_i / w_i where w_i >= weightGuard3d (chapter 04's guard, kWeightGuard on f,
//             in W3's units), else 0
#pragma once

#include <cstdint>

#include "cpu/points.h"
#include "cpu/volume.h"
#include "splatting_cpu.h"  // chapter 04: the kernel shapes f, Kernel, kWeightGuard

namespace going3d {

using sf::cpu::Points;
using sf::cpu::Volume;
using splatting::Kernel;

// sigma3 above: 1 over the integral of f(|q|, 1) over the unit ball.
double kernelNormalisation3d(Kernel kernel);
// W3(r, l) = sigma3 / l^3 f(r, l), r and l in cells.
float kernelW3d(Kernel kernel, float r, float l);
// The weight below which a cell has no velocity: chapter 04's kWeightGuard on f, times sigma3 / l^3.
float weightGuard3d(Kernel kernel, float l);

// The sums above on an n^3 grid.
struct Splat3d {
  Volume weight, momentumU, momentumV, momentumW;
};
// The direct sum: each particle against every cell of the box around it that its support can
// reach (W3 is zero beyond, so the box changes no sum). Particles may lie anywhere.
Splat3d splatDirect3d(const Points& positions, const Points& velocities, Kernel kernel, float l, int n);

// What the later passes read: the velocity normalised by the weight, and the density m w.
struct Grid3d {
  Volume u, v, w, density;
};
Grid3d normalise3d(const Splat3d& splat, float mass, float guard);

// The atomics method's integers where float atomics are missing (as chapter 04's, with a finer
// step: W3 is about sigma3 / l^3 at most, 0.05 at l = 3, where f is 1): each contribution
// rounded to a multiple of 1 / kFixedScale3d and added as int32. A cell that K contributions
// reach is off by at most K / (2 kFixedScale3d); the sums must stay below 2^31 / kFixedScale3d =
// 2048 in magnitude: a fill of ppc particles a cell has w = ppc (at most 16 with chapter 04's
// particles_per_cell), so momenta stay inside for speeds below 128 domain units per second.
constexpr double kFixedScale3d = 1048576.0;  // 2^20
std::int32_t toFixed3d(float value);
// The direct sum in those integers, contribution by contribution: what the fixed-point atomics give.
Splat3d splatFixed3d(const Points& positions, const Points& velocities, Kernel kernel, float l, int n);

}  // namespace going3d
