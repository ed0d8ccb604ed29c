// The wake behind a cylinder (scenes/smoke_past_cylinder.toml; book/07-obstacles.md, "The von
// Karman street"): the shedding frequency from a probe's signal and the Strouhal number St = f D / U
// it gives. The probe rides a few diameters behind the cylinder, which moves through still gas
// (the wind tunnel's flow seen from the cylinder), and records the velocity across its path: near
// zero for a symmetric wake, swinging at the shedding frequency f once a street forms.
#pragma once

#include <vector>

#include "advection_cpu.h"  // chapter 01: Vec2, Velocity, sampleBilinear

namespace wake {

using advection::Vec2;

// A probe's record: the times and the values there, in step order.
struct Signal {
  std::vector<double> t, value;
  void add(double time, double v) {
    t.push_back(time);
    value.push_back(v);
  }
};

// The samples from tStart on, less their mean.
Signal afterStart(const Signal& s, double tStart);

// The zero crossings of `s` (already centred: afterStart), each interpolated linearly between
// the two samples around it.
std::vector<double> zeroCrossings(const Signal& s);
// f = (n - 1) / (2 (t_n - t_1)) from those crossings (n of them span n - 1 half periods); 0 with
// fewer than 3 (not one period).
double crossingFrequency(const Signal& s);
// The frequency in [fMin, fMax] at which |sum_k w_k x_k exp(-2 pi i f t_k)| is largest (w the
// Hann window over the record), searched on `points` frequencies; 0 for an empty record. It says
// whether the signal is one clear tone: then it agrees with crossingFrequency.
double spectralPeak(const Signal& s, double fMin, double fMax, int points = 2000);

// St = f D / U.
inline double strouhal(double frequency, double diameter, double speed) { return frequency * diameter / speed; }

// The measured St(Re) it is held against: Williamson (1988)'s fit of the laminar range,
// 49 < Re < 178 (book/reference/validation.md).
inline double williamson1988(double re) { return -3.3265 / re + 0.1816 + 1.6e-4 * re; }

// Reynolds numbers of the run: U D / nu with the physical viscosity alone, and with the
// semi-Lagrangian fetch's numerical viscosity added (bilinear interpolation at a fraction C of a
// cell smears like a diffusion of U dx (1 - C) / 2, C = U dt / dx, at the speed U of the
// cylinder's neighbourhood: an upper bound on what the fetch adds there). With chapter 03's
// cubic fetch (state_fetch = cubic) the fetch adds about 2 % of that (chapter 03's
// FetchPhysics test), taken as none: effective = physical.
struct Reynolds {
  double physical = 0, effective = 0;
};
Reynolds reynolds(double speed, double diameter, double nu, double dx, double dt, bool cubicFetch);

// Where the probe is: `distance` behind `centre` against the direction of `velocity` (the
// centre itself when the velocity is zero).
Vec2 probePoint(Vec2 centre, Vec2 velocity, double distance);
// The velocity component across the motion at p (domain units), bilinear between cell centres
// of the n x n grid u: (-v_y, v_x) / |v| . u(p), v the cylinder's velocity.
double transverseVelocity(const advection::Velocity& u, Vec2 p, Vec2 velocity);

}  // namespace wake
