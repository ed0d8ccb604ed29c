// How much simulated time a second of wall time buys — the figure the paper's method exists for
// (weak compressibility trades accuracy for steps that are cheap enough to keep up with the
// clock). A factor of 1 is real time; below 1 the simulation falls behind the clock.
//
// The meter is fed each step's dt and the wall seconds the step took; it knows no clock of its
// own, so a test can feed it any times it likes.
#pragma once

#include <deque>
#include <utility>

namespace sf::app {

class RealtimeMeter {
 public:
  // `window`: the wall seconds recent() looks back over.
  explicit RealtimeMeter(double window = 1.0) : window_(window) {}

  void add(double simulatedSeconds, double wallSeconds);
  void reset();

  // Simulated seconds per wall second since the start (or the last reset): the headless run's
  // figure. 0 before the first step.
  double overall() const;
  // The same over the steps of the last `window` wall seconds (at least the last step): the
  // window's live figure.
  double recent() const;

 private:
  double window_;
  double simulated_ = 0, wall_ = 0;                 // since the start
  std::deque<std::pair<double, double>> steps_;     // (simulated, wall) of the recent steps
  double recentSimulated_ = 0, recentWall_ = 0;     // their sums
};

}  // namespace sf::app
