// Chapter 08's exercise, 08.1 (front-to-back compositing with early termination), as data for the
// exercise suite (support.h): the reference passes its check, the shipped stub fails it, and so
// does every common mistake, each named: back-to-front order, no early termination, a sample's
// light not dimmed by the smoke in front, the transmittance updated first or never, a march that
// stops after one sample.
#include "support.h"

namespace {

std::string compositeFile(const std::string& body) {
  return "bool compositeSample(inout vec3 colour, inout float transmittance, float alpha, vec3 emitted) {\n" + body + "}\n";
}

using Wrong = sf::test::WrongAnswer;

sf::test::Exercise frontToBack() {
  // The same three steps with the opacity carried instead of the transmittance.
  return {"08.1", "front-to-back", "08_going_3d/raycast_composite.glsl", {"the smoke is invisible"},
          compositeFile("    float opacity = 1.0 - transmittance;\n"
                        "    colour = colour + (1.0 - opacity) * alpha * emitted;\n"
                        "    opacity = opacity + (1.0 - opacity) * alpha;\n"
                        "    transmittance = 1.0 - opacity;\n"
                        "    return !(transmittance < kOpaque);\n"),
          {Wrong{"Invisible", compositeFile("    return false;\n"), {"the smoke is invisible"}},
           Wrong{"BackToFront",
                 compositeFile("    colour = alpha * emitted + (1.0 - alpha) * colour;\n"
                               "    transmittance *= 1.0 - alpha;\n    return transmittance >= kOpaque;\n"),
                 {"back-to-front order"}},
           Wrong{"NoEarlyTermination",
                 compositeFile("    colour += transmittance * alpha * emitted;\n    transmittance *= 1.0 - alpha;\n    return true;\n"),
                 {"no early termination"}},
           Wrong{"NotDimmed",
                 compositeFile("    colour += alpha * emitted;\n    transmittance *= 1.0 - alpha;\n"
                               "    return transmittance >= kOpaque;\n"),
                 {"not dimmed by the smoke in front"}},
           Wrong{"TransmittanceFirst",
                 compositeFile("    transmittance *= 1.0 - alpha;\n    colour += transmittance * alpha * emitted;\n"
                               "    return transmittance >= kOpaque;\n"),
                 {"updated before the colour"}},
           Wrong{"TransmittanceKept",
                 compositeFile("    colour += transmittance * alpha * emitted;\n    return transmittance >= kOpaque;\n"),
                 {"never falls"}},
           Wrong{"StopsAfterOne",
                 compositeFile("    colour += transmittance * alpha * emitted;\n    transmittance *= 1.0 - alpha;\n    return false;\n"),
                 {"stops after the first sample"}},
           Wrong{"StopsTooEarly",
                 compositeFile("    colour += transmittance * alpha * emitted;\n    transmittance *= 1.0 - alpha;\n"
                               "    return transmittance >= 0.05;\n"),
                 {}}}};
}

}  // namespace

SF_EXERCISE_TESTS(Chapter08, frontToBack());
