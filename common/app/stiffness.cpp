#include "app/stiffness.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "app/params.h"

namespace sf::app {

void declareStiffness(Registry& params) {
  params.addChoice("stiffness", "manual", {"manual", "realtime"},
                   "manual: k as set; realtime: the stiffest k whose dt keeps up with the clock at fps, from the measured step "
                   "cost (at least the floor Mach = 1, within the dt limits), chosen again at most once a second");
  params.all().back().group = "realtime";
}

const char* boundName(StiffnessChoice::Bound bound) {
  switch (bound) {
    case StiffnessChoice::Bound::Budget: return "budget";
    case StiffnessChoice::Bound::Stiffest: return "stiffest in range";
    case StiffnessChoice::Bound::Floor: return "floor (Mach 1)";
    case StiffnessChoice::Bound::Limits: return "other dt limits";
  }
  return "";
}

namespace {

// Where `fits` stops holding in [lo, hi], given that it holds at lo and not at hi and that it
// holds on an interval from lo: bisection in log k (k's ranges span several decades). `first`
// is the largest k found to fit, `second` the smallest found not to, a hair above it.
std::pair<double, double> edgeOf(double lo, double hi, const std::function<bool(double)>& fits) {
  double a = std::log(lo), b = std::log(hi);
  for (int k = 0; k < 200 && b - a > 1e-15 * std::max(1.0, std::abs(a)); ++k) {
    const double m = 0.5 * (a + b);
    (fits(std::exp(m)) ? a : b) = m;
  }
  const double first = a == std::log(lo) ? lo : std::exp(a), second = b == std::log(hi) ? hi : std::exp(b);
  return {std::max(lo, std::min(first, second)), second};
}
double largestWhere(double lo, double hi, const std::function<bool(double)>& fits) {
  const auto [first, second] = edgeOf(lo, hi, fits);
  return fits(first) ? first : lo;
}

}  // namespace

StiffnessModel stiffnessModelOf(const Registry& params) {
  StiffnessModel m;
  if (params.choice("timestep") == "manual") m.refusal = "timestep = manual: its dt does not follow k; set timestep = auto";
  const Param& k = params.param("k");
  m.kMin = k.min;
  m.kMax = k.max;
  return m;
}

StiffnessChoice chooseStiffness(double stepSeconds, double frameSeconds, const StiffnessModel& model) {
  StiffnessChoice out;
  const double kMin = model.kMin, kMax = model.kMax;
  // Whole steps a frame; a free step (cost 0) fits any number of times: the stiffest k.
  const double fit = stepSeconds > 0 ? std::floor(frameSeconds / stepSeconds) : std::numeric_limits<double>::infinity();
  out.stepsPerFrame = int(std::min(fit, double(std::numeric_limits<int>::max())));
  out.dtNeeded = fit >= 1 ? frameSeconds / fit : stepSeconds;

  auto fitsBudget = [&](double k) { return model.dtAt(k) >= out.dtNeeded; };
  if (fitsBudget(kMax)) {
    out.k = kMax;
    out.bound = StiffnessChoice::Bound::Stiffest;
  } else if (!fitsBudget(kMin)) {
    // No k is soft enough: the other limits cap dt below what the budget needs. Going softer than
    // where dt stops growing only costs accuracy, so take the stiffest k with the softest k's dt.
    const double most = model.dtAt(kMin) * (1 - 1e-9);
    out.k = largestWhere(kMin, kMax, [&](double k) { return model.dtAt(k) >= most; });
    out.bound = StiffnessChoice::Bound::Limits;
  } else {
    out.k = largestWhere(kMin, kMax, fitsBudget);
    out.bound = StiffnessChoice::Bound::Budget;
  }

  // The floor: the softest k whose sound is no slower than the scene's flow (Mach 1).
  auto subsonic = [&](double k) { return model.soundAt(k) >= model.speedScale; };
  if (subsonic(kMin)) out.kFloor = kMin;
  else if (!subsonic(kMax)) out.kFloor = kMax;
  else out.kFloor = edgeOf(kMin, kMax, [&](double k) { return !subsonic(k); }).second;
  if (out.k < out.kFloor) {
    out.k = out.kFloor;
    out.bound = StiffnessChoice::Bound::Floor;
  }
  out.c = model.soundAt(out.k);
  out.dt = model.dtAt(out.k);
  out.expectedFactor = stepSeconds > 0 ? out.dt / stepSeconds : std::numeric_limits<double>::infinity();
  return out;
}

void StiffnessClock::reset() {
  skippedFirst_ = false;
  sum_ = 0;
  count_ = 0;
  chosenAt_ = -1;
  chosenCost_ = chosenBudget_ = 0;
}

void StiffnessClock::add(double stepSeconds) {
  if (!skippedFirst_) {
    skippedFirst_ = true;
    return;
  }
  sum_ += stepSeconds;
  ++count_;
}

bool StiffnessClock::due(double now, double frameSeconds, double* cost) {
  if (count_ == 0) return false;
  if (chosen()) {
    if (now - lookedAt_ < interval_) return false;
    lookedAt_ = now;
  } else if (count_ < warmup_) {
    return false;
  }
  const double mean = sum_ / count_;
  sum_ = 0;
  count_ = 0;
  const auto moved = [&](double now_, double then) { return std::abs(now_ - then) > tolerance_ * then; };
  if (chosen() && !moved(mean, chosenCost_) && !moved(frameSeconds, chosenBudget_)) return false;
  chosenAt_ = lookedAt_ = now;
  chosenCost_ = mean;
  chosenBudget_ = frameSeconds;
  *cost = mean;
  return true;
}

}  // namespace sf::app
