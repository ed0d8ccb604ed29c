// Passes: the unit of GPU work. A solver is an ordered PassList built from its parameters;
// each pass is timed on the GPU so the panel and the benchmarks can show what it costs.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "gl/field.h"
#include "gl/handle.h"
#include "gl/shader.h"

namespace sf::gl {

// Draws one triangle that covers the 2D target (lib/fullscreen.vert); the fragment shader of
// the program in use runs once per texel.
void drawFullscreen(Field& target);
// Draw calls and compute dispatches issued by drawFullscreen, drawFullscreenBound and
// dispatchCompute since the program started: a test takes the difference across a step to count
// the draws a solver makes (chapter 03's one pass is one draw).
long drawCount();
// Draws into the framebuffer that is already bound (the window, or a PNG buffer).
void drawFullscreenBound();
// What a picture was coloured by, for its colour bar (in PNGs and in the window's panel): one
// value through `colormap` from `min` to `max`, named with its unit as the bar prints it
// (`label`: "density ρ/ρ0", "speed |u| (domain/s)"). Every display that colours by a value says
// so; a look that colours by none (a lit surface, a mesh) has drawn = false and says what it is
// in `look` ("display = mesh (a lit surface)"), so that --colorbar is refused naming it.
struct ColormapUse {
  bool drawn = false;
  float min = 0, max = 1;
  int colormap = 0;
  std::string label;          // the field and its unit
  double unit = 1;            // the bar's numbers are the values divided by this (rho0, a uniform fill)
  std::string range;          // "" when min and max are parameters; else where they came from ("p98 of |curl|")
  float mapFrom = 0;          // the colours used are the colormap's [mapFrom, 1] (points on a dark background)
  float left = 0, right = 1;  // the share of the picture's width it colours (a split view's half)
  std::string look;           // drawn = false: what the picture is instead

  // Chained onto drawColormap's answer by the display that drew it.
  ColormapUse labelled(std::string text, double inUnitsOf = 1) const {
    ColormapUse u = *this;
    u.label = std::move(text), u.unit = inUnitsOf;
    return u;
  }
  ColormapUse rangeFrom(std::string source) const {
    ColormapUse u = *this;
    u.range = std::move(source);
    return u;
  }
  ColormapUse covering(float fromLeft, float toRight) const {
    ColormapUse u = *this;
    u.left = fromLeft, u.right = toRight;
    return u;
  }
};
// A picture coloured by no value: `look` says which display it is and what it shows.
inline ColormapUse noColormap(std::string look) {
  ColormapUse u;
  u.look = std::move(look);
  return u;
}
// The display pass of every chapter (lib/display.frag, built by the chapter so that it hot
// reloads with its other programs): one channel of `field` through colormap `colormap` (0
// viridis, 1 grey, 2 diverging, 3 black body), min at the bottom of the map and max at the top, into the
// framebuffer that is bound. Returns what it coloured by (unnamed: the display adds its label).
ColormapUse drawColormap(const Program& display, const Field& field, int channel, float min, float max, int colormap);
// Runs a compute program over width x height x depth invocations in groups of `local` and waits
// for its image and texture writes to be visible. Needs OpenGL 4.3 (ContextInfo::hasCompute).
void dispatchCompute(int width, int height, int depth, int localX, int localY = 1, int localZ = 1);
// Sets every 32-bit word of the storage buffer `buffer` to 0 (0.0f and int 0 share their bits):
// the atomics splats' and the gather's sums and counts before they are added into.
void clearStorage(GLuint buffer);

// GL_TIME_ELAPSED around a piece of GPU work. Results arrive a few frames later without
// stalling the pipeline; ms() is the latest one available (0 before the first). Its queries are
// handles, so a timer moves (a moved-from one holds none) and is never copied.
class GpuTimer {
 public:
  GpuTimer();

  void begin();
  void end();
  double ms();              // polls without waiting
  double waitMs();          // waits for the latest query (benchmarks, tests)

 private:
  static constexpr int kRing = 4;
  std::array<Query, kRing> queries_;
  bool flushAfterBegin_ = false;  // llvmpipe only, see GpuTimer::GpuTimer
  std::array<bool, kRing> pending_{};
  int next_ = 0;
  int latest_ = -1;
  double ms_ = 0;
};

// A pass's read budget: the most one cell of its target reads, each texelFetch one texel and a
// filtered texture() the four it blends, summed over the pass's draws. On a bandwidth-bound
// GPU a pass costs about what it reads, so --describe and the bench list print it ("reads 13
// texels a cell"). The solver declares it beside the pass, for the branches its parameters
// take: a number, or a function of live parameters that change the branches without
// rebuilding the pass list (a limiter). A test counts it independently from the shaders the
// pass runs (tests/support/read_count.h).
//
// A pass over particles (vertex, geometry and compute shaders run once a particle) reads per
// particle, and a compute pass also reads storage buffers: a budget is then a sum of parts,
// each a count per Unit of one Kind ("reads 8 texels a particle, 4 buffer values a particle").
// A buffer value is one element a shader reads from a storage buffer (a float, an int, a vec4)
// or one float of a vertex attribute the vertex shader is given. A count that follows the data
// (a bin's particles) is a function too, of the state the pass last left.
struct Reads {
  enum Unit { Cell, Particle };
  enum Kind { Texels, BufferValues };
  struct Part {
    std::function<int()> count;
    Unit per = Cell;
    Kind of = Texels;
  };

  Reads() = default;  // not declared (printed as nothing)
  Reads(int texels) : Reads(texels, Cell) {}  // texels a cell
  Reads(std::function<int()> texels) : Reads(std::move(texels), Cell) {}
  Reads(int n, Unit per, Kind of = Texels) : Reads(std::function<int()>([n] { return n; }), per, of) {}
  Reads(std::function<int()> n, Unit per, Kind of = Texels) { parts.push_back({std::move(n), per, of}); }
  // This budget and another part: what one pass's several shaders read.
  Reads plus(Reads more) const {
    Reads sum = *this;
    for (Part& p : more.parts) sum.parts.push_back(std::move(p));
    return sum;
  }

  bool declared() const { return !parts.empty(); }
  // The count per `per` of `of` as the parameters stand now, summed over the parts; 0 for a
  // budget without such a part, -1 for one not declared.
  int of(Unit per, Kind of) const;

  std::vector<Part> parts;
};

struct Pass {
  std::string name;
  std::function<void()> run;
  GpuTimer timer;
  double ms = 0;   // latest GPU time of this pass, summed over repeats within one step
  std::string by;  // the effect that added it ("" for the solver's own), for --describe and the panel
  Reads reads;     // its read budget
  // The texels a cell reads as the parameters stand now, -1 when not declared.
  int texelsRead() const { return reads.of(Reads::Cell, Reads::Texels); }
};

// "reads N texels a cell" for a pass that declares its budget, "" for one that does not; a
// budget of several units or kinds names each that is not zero, cells first, texels before
// buffer values ("reads 8 texels a particle, 4 buffer values a particle").
std::string readsNote(const Pass& pass);

class PassList {
 public:
  void clear() { passes_.clear(), by_.clear(); }
  // Adds a pass at the end, marked as added by `by()` (app::Step sets it around an effect's passes).
  void add(std::string name, std::function<void()> run, Reads reads = {});
  void setBy(std::string effect) { by_ = std::move(effect); }
  const std::string& by() const { return by_; }
  // Runs every pass in order, each inside its timer.
  void run();
  // Collects the timers' latest results (waiting for them if `wait`).
  void collect(bool wait = false);
  double totalMs() const;
  std::vector<std::string> names() const;
  const std::vector<Pass>& passes() const { return passes_; }

 private:
  std::vector<Pass> passes_;
  std::string by_;
};

}  // namespace sf::gl
