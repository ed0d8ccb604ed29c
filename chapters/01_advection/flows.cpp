#include "flows.h"

#include <cmath>

namespace advection {

namespace {
constexpr double kPi = 3.141592653589793;
}

const char* name(Flow f) {
  switch (f) {
    case Flow::Translation: return "translation";
    case Flow::Rotation: return "rotation";
    case Flow::Vortex: return "vortex";
    case Flow::Deformation: return "deformation";
  }
  return "?";
}

void velocityAt(const FlowSpec& flow, double x, double y, double t, double* u, double* v) {
  switch (flow.kind) {
    case Flow::Translation:
      *u = flow.u, *v = flow.v;
      return;
    case Flow::Rotation: {
      const double omega = 2 * kPi / flow.period;
      *u = omega * (0.5 - y), *v = omega * (x - 0.5);
      return;
    }
    case Flow::Vortex:
    case Flow::Deformation: {
      const double sx = std::sin(kPi * x), sy = std::sin(kPi * y);
      const double scale = flow.kind == Flow::Deformation ? std::cos(kPi * t / flow.period) : 1.0;
      *u = scale * sx * sx * std::sin(2 * kPi * y);
      *v = -scale * std::sin(2 * kPi * x) * sy * sy;
      return;
    }
  }
}

Velocity sampleFlow(const FlowSpec& flow, int n, double t) {
  Velocity vel{Grid(n, n), Grid(n, n)};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      double u = 0, v = 0;
      velocityAt(flow, (i + 0.5) / n, (j + 0.5) / n, t, &u, &v);
      vel.u(j, i) = float(u), vel.v(j, i) = float(v);
    }
  return vel;
}

double peakSpeed(const FlowSpec& flow, int n) {
  const Velocity vel = sampleFlow(flow, n, 0.0);
  return std::sqrt((vel.u.square() + vel.v.square()).maxCoeff());
}

// [listing steps-for]
int stepsFor(double period, double peakSpeed, int n, double cfl) {
  const double steps = period * peakSpeed * n / cfl;
  return std::max(1, int(std::ceil(steps - 1e-9)));  // 1e-9: a whole number stays itself
}
// [/listing]

bool startingPoint(const FlowSpec& flow, double x, double y, double t, double* x0, double* y0) {
  switch (flow.kind) {
    case Flow::Translation:
      *x0 = x - flow.u * t, *y0 = y - flow.v * t;
      return true;
    case Flow::Rotation: {
      const double a = -2 * kPi * t / flow.period, c = std::cos(a), s = std::sin(a);
      *x0 = 0.5 + c * (x - 0.5) - s * (y - 0.5);
      *y0 = 0.5 + s * (x - 0.5) + c * (y - 0.5);
      return true;
    }
    case Flow::Deformation: {
      const double periods = t / flow.period;
      if (std::abs(periods - std::round(periods)) > 1e-6) return false;
      *x0 = x, *y0 = y;
      return true;
    }
    case Flow::Vortex:
      if (t != 0) return false;
      *x0 = x, *y0 = y;
      return true;
  }
  return false;
}

void declareFlowParameters(sf::app::Registry& p) {
  p.addChoice("flow", "rotation", {"translation", "rotation", "vortex", "deformation"},
              "the prescribed velocity: uniform, solid-body turn, LeVeque's vortex, the vortex reversing at T/2");
  p.addFloat("period", 6.283185307179586, 0.1, 100, "s",
             "T: one revolution (rotation), back to the start (deformation), a run's length (others)");
  p.addFloat("translation_u", 0.5, -4, 4, "domain/s", "x velocity of the translation flow");
  p.addFloat("translation_v", 0.25, -4, 4, "domain/s", "y velocity of the translation flow");
  p.addFloat("cfl", 1, 0.05, 8, "cells/step", "largest |u| dt/dx; dt = T/N for the fewest steps N within it");
}

FlowSpec flowFromParameters(const sf::app::Registry& p) {
  return {Flow(p.i("flow")), p.number("period"), p.number("translation_u"), p.number("translation_v")};
}

}  // namespace advection
