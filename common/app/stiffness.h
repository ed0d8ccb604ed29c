// Stiffness from the budget (`stiffness = manual | realtime`): the weakly compressible method
// trades accuracy for speed through one number, the stiffness k. A stiffer k gives a faster sound
// c, a smaller acoustic dt and a smaller density error; a softer one a larger dt. `realtime`
// chooses the stiffest k whose dt still keeps simulated time level with wall time, from the
// measured cost of a step and the frame budget (1/fps):
//   steps per frame  n = floor(budget / cost)            (at least one step a frame)
//   dt needed           = budget / n, or cost when n = 0  (so that dt / cost >= 1: real time)
//   k                   = the largest k in the chapter's range with dt(k) >= dt needed,
// then raised to the floor: the k whose sound speed equals the scene's speed (Mach 1; below it
// the liquid is a gas, its sound slower than its flow). A chapter states its own dt(k) (its dt
// rule with k put in: the acoustic limit and whichever other limits bind) and c(k); the framework
// measures, chooses and sets the parameter `k` (Session), at most once a second.
#pragma once

#include <functional>
#include <string>

namespace sf::app {

class Registry;

// The parameter `stiffness` (manual | realtime), in the real-time group the panel shows together
// with `pace` and `fps`; a chapter with a stiffness `k` declares it beside k.
void declareStiffness(Registry& params);

// What a solver says about its stiffness, for the choice below.
struct StiffnessModel {
  // Why `stiffness = realtime` cannot drive this solver as its parameters are now ("" when it
  // can): e.g. timestep = manual, whose dt does not follow k.
  std::string refusal;
  double kMin = 0, kMax = 0;           // the parameter k's declared range
  std::function<double(double)> dtAt;  // k -> the dt the solver would take (non-increasing in k)
  std::function<double(double)> soundAt;  // k -> the sound speed c the acoustic limit uses, domain/s
  double speedScale = 0;               // the scene's speed, domain/s: the floor is Mach = speedScale / c = 1
};

// What every solver's model starts from: k's declared range, and the refusal where timestep =
// manual (its dt does not follow k). The solver adds dtAt, soundAt and speedScale.
StiffnessModel stiffnessModelOf(const Registry& params);

struct StiffnessChoice {
  enum class Bound { Budget, Stiffest, Floor, Limits };
  double k = 0, c = 0, dt = 0;
  double kFloor = 0;           // the k at Mach 1 (kMin where even that is faster than the scene)
  int stepsPerFrame = 0;       // whole steps of the measured cost that fit one frame
  double dtNeeded = 0;         // the dt that would keep level with the clock
  double expectedFactor = 0;   // dt / cost: the realtime factor this k should run at
  // What set k: the budget (real time, as stiff as it allows); the stiffest k of the range (the
  // budget allows more); the floor (real time would need a gas); the other dt limits (no k is
  // soft enough: the advective or viscous limit binds before the acoustic one).
  Bound bound = Bound::Budget;
  bool realtime() const { return expectedFactor >= 1 - 1e-9; }
};

// A name for the panel ("budget", "stiffest", "floor (Mach 1)", "other dt limits").
const char* boundName(StiffnessChoice::Bound bound);

// The choice: `stepSeconds` the measured wall cost of one step, `frameSeconds` the budget of one
// displayed frame (1 / fps). Pure: the same arguments give the same k.
StiffnessChoice chooseStiffness(double stepSeconds, double frameSeconds, const StiffnessModel& model);

// When to choose again: fed the wall cost of each step, it answers due() when a choice is owed —
// the first once a few steps are measured, later ones only when at least `interval` wall seconds
// have passed since the last and the mean cost since then, or the budget, moved by more than
// `tolerance` (a fraction). The wall clock is the caller's, so a test can feed any times.
class StiffnessClock {
 public:
  explicit StiffnessClock(double interval = 1.0, double tolerance = 0.1, int warmup = 4)
      : interval_(interval), tolerance_(tolerance), warmup_(warmup) {}
  void reset();
  void add(double stepSeconds);  // one step's cost (the first step after a reset is skipped: it compiles shaders)
  // Whether to choose now, at wall time `now` with frame budget `frameSeconds`; when it answers
  // true, `cost` gets the mean step cost to choose from and the clock restarts its window.
  bool due(double now, double frameSeconds, double* cost);
  bool chosen() const { return chosenAt_ >= 0; }

 private:
  double interval_, tolerance_;
  int warmup_;
  bool skippedFirst_ = false;
  double sum_ = 0;
  int count_ = 0;
  double chosenAt_ = -1, lookedAt_ = 0, chosenCost_ = 0, chosenBudget_ = 0;
};

}  // namespace sf::app
