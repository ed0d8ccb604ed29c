#include "app/pace.h"

#include "app/params.h"

namespace sf::app {

void declarePace(Registry& params) {
  params.addChoice("pace", "free", {"free", "realtime"},
                   "window: free takes one step a frame; realtime as many as keep simulated time level with wall time at fps "
                   "(headless: no clock to keep up with, the same as free)");
  params.all().back().group = "realtime";
  params.addFloat("fps", 60, 1, 240, "1/s", "the frame rate the real-time pace and stiffness = realtime budget for");
  params.all().back().group = "realtime";
}

void Pace::restart(double wall, double simulated) {
  wall0_ = wall;
  simulated0_ = simulated;
}

bool Pace::stepMore(double frameStart, double wall, double simulated, double dt, double frameSeconds, int stepsSoFar) const {
  // The frame is shown at its end: the run steps up to that time, to the step that ends nearest it.
  if (simulated + 0.5 * dt > target(frameStart + frameSeconds)) return false;
  return stepsSoFar == 0 || wall - frameStart < frameSeconds;
}

void Pace::beginFrame(double frameStart, double simulated, double frameSeconds) {
  if (target(frameStart) - simulated <= frameSeconds) return;
  restart(frameStart, simulated);  // level with the clock from this frame on
  droppedAt_ = frameStart;
}

void Pace::endFrame(double frameStart, double simulated, double frameSeconds) {
  if (target(frameStart + frameSeconds) - simulated <= frameSeconds) return;
  restart(frameStart, simulated);  // from the next frame on, level with the clock again
  droppedAt_ = frameStart;
}

}  // namespace sf::app
