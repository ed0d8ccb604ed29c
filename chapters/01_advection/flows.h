// The prescribed flows that carry the dye, in domain units ([0, 1] across) and seconds. The GPU
// fills the velocity texture from the same formulas (shaders/01_advection/velocity.frag).
#pragma once

#include <string>

#include "advection_cpu.h"
#include "app/params.h"

namespace advection {

// In the order of the `flow` parameter's choices (velocity.frag's u_flow).
enum class Flow { Translation, Rotation, Vortex, Deformation };

struct FlowSpec {
  Flow kind = Flow::Rotation;
  // rotation: one revolution; deformation: the flow reverses at T/2 and the dye is back at T;
  // translation and vortex: only the length of "one period" of a run.
  double period = 6.283185307179586;
  double u = 0.5, v = 0.25;  // translation velocity

  bool operator==(const FlowSpec& o) const { return kind == o.kind && period == o.period && u == o.u && v == o.v; }
  bool operator!=(const FlowSpec& o) const { return !(*this == o); }
};

const char* name(Flow f);

// The parameters of a flow (flow, period, translation_u, translation_v, cfl), for chapter 01
// and the chapters whose particles chapter 01's flows carry (04), and the flow they set.
void declareFlowParameters(sf::app::Registry& params);
FlowSpec flowFromParameters(const sf::app::Registry& params);

// [listing flows]
// u(x, y, t):
//   translation  (u, v)
//   rotation     (2 pi / T) (0.5 - y, x - 0.5)                   about the centre
//   vortex       (dpsi/dy, -dpsi/dx), psi = sin^2(pi x) sin^2(pi y) / pi   (LeVeque 1996)
//   deformation  the vortex times cos(pi t / T): it stretches the dye, then undoes it
void velocityAt(const FlowSpec& flow, double x, double y, double t, double* u, double* v);
// [/listing]

// The flow at time t on the cell centres of an n x n grid.
Velocity sampleFlow(const FlowSpec& flow, int n, double t);
// The largest |u| on the cell centres over all times (the deformation's peaks at t = 0).
double peakSpeed(const FlowSpec& flow, int n);
// [listing time-step]
// The time step: the fewest whole steps N that make one period T with |u|max dt / dx <= cfl;
// then dt = T / N, and N steps are exactly one revolution (or one return, one run).
int stepsFor(double period, double peakSpeed, int n, double cfl);
// [/listing]
inline int stepsPerPeriod(const FlowSpec& flow, int n, double cfl) { return stepsFor(flow.period, peakSpeed(flow, n), n, cfl); }

// Where the fluid at (x, y) at time t was at t = 0, where the flow says so in closed form:
// translation and rotation at every t, the deformation at whole periods. False otherwise.
bool startingPoint(const FlowSpec& flow, double x, double y, double t, double* x0, double* y0);

}  // namespace advection
