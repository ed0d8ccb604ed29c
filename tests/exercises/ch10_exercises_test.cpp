// Chapter 10's exercise, 10.1 (the wind effect's drag, windPush), as data for the exercise suite
// (support.h): the reference passes its check, the shipped stub fails it, and so does every
// trivial or nearly-right answer, each named where the check can name the mistake.
#include "support.h"

namespace {

std::string pushFile(const std::string& body) { return "vec2 windPush(vec2 u, vec2 w, float drag, float dt) {\n" + body + "}\n"; }

using Wrong = sf::test::WrongAnswer;

sf::test::Exercise windDrag() {
  // The same relaxation written as a blend: mix(w, u, exp(-drag dt)).
  return {"10.1", "wind-drag", "10_scenes/wind_push.glsl", {"unchanged input?"}, pushFile("    return mix(w, u, exp(-drag * dt));\n"),
          {Wrong{"Unchanged", pushFile("    return u;\n"), {"unchanged input?"}},
           Wrong{"Zero", pushFile("    return vec2(0.0);\n"), {"unchanged input?"}},
           Wrong{"WindAtOnce", pushFile("    return w;\n"), {"the wind imposed at once"}},
           Wrong{"ExplicitEuler", pushFile("    return u + dt * drag * (w - u);\n"), {"explicit Euler"}},
           Wrong{"NoDt", pushFile("    return w + (u - w) * exp(-drag);\n"), {"dt missing"}},
           Wrong{"AwayFromTheWind", pushFile("    return w + (u - w) * exp(drag * dt);\n"), {}},
           Wrong{"PushedNotDragged", pushFile("    return u + w * dt;\n"), {}}},
          "unchanged input?"};
}

}  // namespace

SF_EXERCISE_TESTS(Chapter10, windDrag());
