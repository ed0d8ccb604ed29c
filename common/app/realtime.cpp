#include "app/realtime.h"

namespace sf::app {

void RealtimeMeter::add(double simulatedSeconds, double wallSeconds) {
  simulated_ += simulatedSeconds;
  wall_ += wallSeconds;
  steps_.emplace_back(simulatedSeconds, wallSeconds);
  recentSimulated_ += simulatedSeconds;
  recentWall_ += wallSeconds;
  // Forget the oldest steps while the rest still span the window.
  while (steps_.size() > 1 && recentWall_ - steps_.front().second >= window_) {
    recentSimulated_ -= steps_.front().first;
    recentWall_ -= steps_.front().second;
    steps_.pop_front();
  }
}

void RealtimeMeter::reset() { *this = RealtimeMeter(window_); }

double RealtimeMeter::overall() const { return wall_ > 0 ? simulated_ / wall_ : 0; }

double RealtimeMeter::recent() const { return recentWall_ > 0 ? recentSimulated_ / recentWall_ : 0; }

}  // namespace sf::app
