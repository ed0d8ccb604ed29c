// Chapter 08's exercises as data for the exercise suite (support.h): the reference passes its
// check, the shipped stub fails it, and so does every common mistake, each named.
//   08.1 (front-to-back compositing with early termination): back-to-front order, no early
//        termination, a sample's light not dimmed by the smoke in front, the transmittance
//        updated first or never, a march that stops after one sample.
//   08.2 (the trilinear sample): the nearest cell, no half-cell shift, the z blend weighted by y,
//        no z blend, no clamp at the walls.
//   08.3 (the layer index of the layered splat): every square in the particle's own layer, the
//        layer from y or x, the layers counted back to front (either function), no half cell in
//        z, the layers below the particle's own left out.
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

std::string sampleFile(const std::string& body) {
  return "#include \"lib/volume_sampling.glsl\"\nvec4 sampleVolume(sampler3D field, vec3 p) {\n" + body + "}\n";
}

// The eight cells blended with the fraction of each axis, written with `weights` between `mix`.
std::string trilinearBody(const std::string& shift, const std::string& zWeight, const std::string& fetch = "fetchClamped3(field, ") {
  return "    vec3 q = p" + shift + ";\n    vec3 c = floor(q);\n    vec3 f = q - c;\n    ivec3 i = ivec3(c);\n"
         "    vec4 a = mix(" + fetch + "i), " + fetch + "i + ivec3(1, 0, 0)), f.x);\n"
         "    vec4 b = mix(" + fetch + "i + ivec3(0, 1, 0)), " + fetch + "i + ivec3(1, 1, 0)), f.x);\n"
         "    vec4 d = mix(" + fetch + "i + ivec3(0, 0, 1)), " + fetch + "i + ivec3(1, 0, 1)), f.x);\n"
         "    vec4 e = mix(" + fetch + "i + ivec3(0, 1, 1)), " + fetch + "i + ivec3(1, 1, 1)), f.x);\n"
         "    return mix(mix(a, b, f.y), mix(d, e, f.y), " + zWeight + ");\n";
}

sf::test::Exercise trilinearSample() {
  // The same blend written with explicit weights, z first.
  const std::string weights =
      "    vec3 q = p - 0.5;\n    ivec3 i = ivec3(floor(q));\n    vec3 f = q - floor(q);\n    vec4 sum = vec4(0.0);\n"
      "    for (int dz = 0; dz < 2; ++dz)\n      for (int dy = 0; dy < 2; ++dy)\n        for (int dx = 0; dx < 2; ++dx) {\n"
      "          vec3 w = mix(1.0 - f, f, vec3(dx, dy, dz));\n"
      "          sum += w.x * w.y * w.z * fetchClamped3(field, i + ivec3(dx, dy, dz));\n        }\n    return sum;\n";
  return {"08.2", "trilinear-sample", "08_going_3d/sample_volume.glsl", {"the nearest cell"}, sampleFile(weights),
          {Wrong{"Nearest", sampleFile("    return fetchClamped3(field, ivec3(floor(p)));\n"), {"the nearest cell"}},
           Wrong{"NoHalfCell", sampleFile(trilinearBody("", "f.z")), {"no half-cell shift"}},
           Wrong{"ZWithYWeight", sampleFile(trilinearBody(" - 0.5", "f.y")), {"weighted by the y fraction"}},
           Wrong{"NoZBlend", sampleFile(trilinearBody(" - 0.5", "0.0")), {"no blend along z"}},
           Wrong{"NoClamp",
                 "#include \"lib/volume_sampling.glsl\"\nvec4 fetchAsItComes(sampler3D f, ivec3 c) { return texelFetch(f, c, 0); }\n"
                 "vec4 sampleVolume(sampler3D field, vec3 p) {\n" + trilinearBody(" - 0.5", "f.z", "fetchAsItComes(field, ") + "}\n",
                 {"fetchClamped3"}}}};
}

std::string layerFile(const std::string& layer, const std::string& z) {
  return "int splatLayer(vec3 centre, int invocation) {\n    return " + layer + ";\n}\n"
         "float layerCentreZ(int layer) {\n    return " + z + ";\n}\n";
}

sf::test::Exercise splatLayer() {
  // The invocations visiting the layers top down, the centre written as the layer's middle.
  const std::string around = "int(floor(centre.z)) - REACH + invocation", centre = "float(layer) + 0.5";
  return {"08.3", "splat-layer", "08_going_3d/splat3d_layer.glsl", {"the particle's own layer"},
          layerFile("int(floor(centre.z)) + REACH - invocation", "(float(layer) + float(layer + 1)) / 2.0"),
          {Wrong{"OwnLayer", layerFile("int(floor(centre.z))", centre), {"own layer"}},
           Wrong{"FromY", layerFile("int(floor(centre.y)) - REACH + invocation", centre), {"an axis swapped", "y"}},
           Wrong{"FromX", layerFile("int(floor(centre.x)) - REACH + invocation", centre), {"an axis swapped", "x"}},
           Wrong{"BackToFront", layerFile("int(u_cells) - 1 - (" + around + ")", centre), {"back to front"}},
           Wrong{"BackToFrontZ", layerFile(around, "u_cells - float(layer) - 0.5"), {"back to front"}},
           Wrong{"NoHalfCell", layerFile(around, "float(layer)"), {"no half-cell offset in z"}},
           Wrong{"OnlyAbove", layerFile("int(floor(centre.z)) + invocation", centre), {"the support below it"}},
           Wrong{"OneLayerShort", layerFile("int(floor(centre.z)) - REACH + 1 + invocation", centre), {}}}};
}

}  // namespace

SF_EXERCISE_TESTS(Chapter08, frontToBack(), trilinearSample(), splatLayer());
