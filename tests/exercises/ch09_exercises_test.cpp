// Chapter 09's exercises as data for the exercise suite (support.h): the reference passes its
// check, the shipped stub fails it, and so does every common mistake, each named.
//   09.1 (the counting sort's scan): an inclusive sum, runs that each start at 0, the end of
//        the last list not written, thread 0's scan of the runs left out.
//   09.2 (the symmetric pressure term): its own pressure only, the neighbour's only, densities
//        not squared, (P_i + P_j) / (2 rho_i rho_j), the sign turned.
#include "support.h"

namespace {

using Wrong = sf::test::WrongAnswer;

// scan.comp with `runs` (each thread's sum of its run into runStart[t]), `scanRuns` (thread 0's
// scan of the runs' totals, in place, and start[cells]) and `writes` (each thread's starts).
std::string scanFile(const std::string& scanRuns, const std::string& writes) {
  return "#version 430 core\nlayout(local_size_x = 256) in;\n#include \"09_measuring/sph.glsl\"\nshared int runStart[256];\n"
         "void main() {\n    int t = int(gl_LocalInvocationID.x);\n    int cells = u_across * u_across;\n"
         "    int run = (cells + 255) / 256;\n    int first = min(t * run, cells), last = min(first + run, cells);\n"
         "    int total = 0;\n    for (int c = first; c < last; ++c) total += counts[c];\n    runStart[t] = total;\n"
         "    barrier();\n" + scanRuns + "    barrier();\n" + writes + "}\n";
}
const std::string kScanRuns =
    "    if (t == 0) {\n        int sum = 0;\n        for (int k = 0; k < 256; ++k) { int here = runStart[k]; runStart[k] = sum; sum += here; }\n"
    "        start[cells] = sum;\n    }\n";
const std::string kWrites = "    int offset = runStart[t];\n    for (int c = first; c < last; ++c) { start[c] = offset; offset += counts[c]; }\n";

sf::test::Exercise scan() {
  // Thread 0 alone walks every cell: slow, but right.
  const std::string serial =
      "#version 430 core\nlayout(local_size_x = 256) in;\n#include \"09_measuring/sph.glsl\"\nvoid main() {\n"
      "    if (gl_LocalInvocationID.x != 0u) return;\n    int cells = u_across * u_across, sum = 0;\n"
      "    for (int c = 0; c < cells; ++c) { start[c] = sum; sum += counts[c]; }\n    start[cells] = sum;\n}\n";
  return {"09.1", "counting-sort-scan", "09_measuring/scan.comp", {"every cell starts at 0"}, serial,
          {Wrong{"Inclusive", scanFile(kScanRuns, "    int offset = runStart[t];\n    for (int c = first; c < last; ++c) { offset += counts[c]; start[c] = offset; }\n"),
                 {"an inclusive sum"}},
           Wrong{"RunsFromZero", scanFile(kScanRuns, "    int offset = 0;\n    for (int c = first; c < last; ++c) { start[c] = offset; offset += counts[c]; }\n"),
                 {"each thread's run starts at 0"}},
           Wrong{"NoEnd",
                 scanFile("    if (t == 0) {\n        int sum = 0;\n        for (int k = 0; k < 256; ++k) { int here = runStart[k]; runStart[k] = sum; sum += here; }\n    }\n",
                          kWrites),
                 {"start[cells]"}},
           Wrong{"RunsNotScanned", scanFile("", kWrites), {}}}};
}

std::string termFile(const std::string& body) {
  return "float pressureTerm(float pressureI, float rhoI, float pressureJ, float rhoJ) {\n" + body + "}\n";
}

sf::test::Exercise pressureTerm() {
  return {"09.2", "symmetric-pressure", "09_measuring/pressure_term.glsl", {"nothing pushes"},
          termFile("    float a = pressureI / rhoI / rhoI;\n    float b = pressureJ / rhoJ / rhoJ;\n    return b + a;\n"),
          {Wrong{"OwnOnly", termFile("    return 2.0 * pressureI / (rhoI * rhoI);\n"), {"only its own pressure", "do not cancel"}},
           Wrong{"NeighbourOnly", termFile("    return 2.0 * pressureJ / (rhoJ * rhoJ);\n"), {"only its neighbour's pressure"}},
           Wrong{"NotSquared", termFile("    return pressureI / rhoI + pressureJ / rhoJ;\n"), {"not squared"}},
           Wrong{"Averaged", termFile("    return 0.5 * (pressureI + pressureJ) / (rhoI * rhoJ);\n"), {"not the form"}},
           Wrong{"Pulling", termFile("    return -(pressureI / (rhoI * rhoI) + pressureJ / (rhoJ * rhoJ));\n"), {"sign is turned"}}}};
}

}  // namespace

SF_EXERCISE_TESTS(Chapter09, scan(), pressureTerm());
