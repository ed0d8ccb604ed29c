// The window's pace (`pace = free | realtime`, `fps`): free takes one step a displayed frame, as
// fast as frames come; realtime keeps simulated time level with wall time. Each frame it takes
// as many steps as bring the simulated time up to the wall time elapsed since the pace started,
// within the frame's budget of 1/fps wall seconds (one step at least, so a step dearer than a
// frame still moves), and the window then waits out the rest of the frame. A machine that
// cannot keep up leaves a debt; more than a frame's worth is dropped (the pace starts again from
// where the run is, rather than race to catch up later) and the pace counts as behind for a
// second: the panel shows its realtime factor in red.
//
// Headless there is no clock to keep level with: pace = realtime changes nothing there, the run
// steps as fast as it can and its realtime_factor is the same measurement (the stats, the last line).
//
// The unit knows no clock: the window passes glfwGetTime(), a test any times it likes.
#pragma once

namespace sf::app {

class Registry;

// `pace` and `fps`, in the real-time group (every chapter: Chapter::declareAll).
void declarePace(Registry& params);

class Pace {
 public:
  // Keep level from here: simulated time `simulated` at wall time `wall` (the pace turned on, a
  // resume after a pause, a rebuild).
  void restart(double wall, double simulated);
  // Whether the frame that began at `frameStart` takes another step now (wall time `wall`, the
  // run at `simulated`, its next step `dt` long): while the step's middle is not past the time
  // the frame is shown (its end, frameStart + frameSeconds) and the frame's budget is not spent
  // (`stepsSoFar`: the steps this frame took already; the first is always within it).
  bool stepMore(double frameStart, double wall, double simulated, double dt, double frameSeconds, int stepsSoFar) const;
  // A frame begins at `frameStart` with the run at `simulated`: a debt of more than one frame,
  // left by wall time that passed outside the stepping (a frame that drew slowly, its shaders
  // compiling; a stall of the machine), is dropped here, before the frame could race after it.
  void beginFrame(double frameStart, double simulated, double frameSeconds);
  // The frame's stepping is done with the run at `simulated`: drops a debt of more than one frame.
  void endFrame(double frameStart, double simulated, double frameSeconds);
  // Whether the pace dropped a debt within the last second before `wall`: the machine cannot keep up.
  bool behind(double wall) const { return droppedAt_ >= 0 && wall - droppedAt_ < 1.0; }
  // The simulated time the run should have reached by wall time `wall`.
  double target(double wall) const { return simulated0_ + (wall - wall0_); }

 private:
  double wall0_ = 0, simulated0_ = 0;
  double droppedAt_ = -1;
};

}  // namespace sf::app
