// Chapter 05's solver: the PIC/FLIP liquid of the paper's §3.4 on the GPU (book/05-pic-flip-
// liquid.md). The particles are the liquid; each step they are splatted to a grid (chapter 04's
// Splatter), the grid takes the forces (chapter 02's weakly compressible pressure and gravity),
// and the particles take the grid's change back and move through it. pic_flip_cpu.h writes every
// pass out as its CPU twin.
//
// The step (buildStep in pic_flip.cpp, top to bottom, one line a pass): dt limits, splat
// <method>, normalise, forces, walls, blend, move, with the effects' passes at the stages below
// (Stage): chapter 05's wall_density (a texture, no pass), projection (divergence, jacobi,
// project) and emitter (emit), and a later chapter's (LiquidEffects: chapter 07's obstacles).
//
// Fields: the Splatter's "splat" and "grid"; "velocity new" (u^{n+1}, ping-pong); "wall density"
// (wall_density); chapter 02's "divergence", "phi" (projection); "speed" (display = speed), "look
// surface", "look smoothed" (display = look, the picture passes'). The particle set "particles".
// Scenes: chapter 01's [[shape]]s seed the liquid, with optional u, v (domain/s) for their
// particles; [[emitter]] x, y, radius, u, v, rate (pic_flip::Emitter). Bad input exits 2.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/grid_solver.h"
#include "gl/field.h"
#include "gl/particles.h"
#include "pic_flip_cpu.h"
#include "splatter.h"

namespace pic_flip {

// The chapter's parameters, declared once for the panel, --set, scenes and --list-params:
//   chapter 04's splat parameters (declareSplatParameters; particles_per_cell default 1, scenes
//   set 4 or 8), resolution (16-1024, rebuilds), precision (rebuilds), pressure (paper|eos),
//   k, gamma, pressure_clamp (eos only), rest_density (initial|manual), rho0 (manual),
//   gravity (domain/s^2), timestep (auto|manual), dt, safety, r (0..1), integrator (rk2|euler),
//   max_particles (the buffer when the scene pours, rebuilds), display (look|particles|density|
//   surface|speed), surface_threshold, the look's look_blur, look_light, look_tint, look_depth,
//   look_foam, foam_speed, then colormap, display_max, brush_radius.
void declareParameters(sf::app::Registry& params);
std::vector<sf::app::EffectSpec> effects();

// The parts of a step, in the order they run (the stage of sf::app::Effect::addPasses).
enum Stage : int {
  Prepare,     // what the dt limits read, made before them (chapter 07's mask distance, on the first step)
  Limits,      // dt limits
  Splat,       // splat <method>, normalise
  ForceStage,  // forces, walls
  Boundaries,  // what u^{n+1} must obey inside the domain (chapter 07's obstacles)
  Projection,  // the projection effect's divergence, jacobi, project
  Particles,   // blend, move
  Correction,  // the particles put right after their move (chapter 07's push out)
  EmitStage,   // the emitter effect's emit
  kStages
};

class PicFlip;

// A liquid effect: what it makes and its passes (sf::app::Effect), and what it adds to the
// readbacks, the stats and the picture.
class LiquidEffect : public sf::app::Effect {
 public:
  // Its fields for --dump and the tests, appended to `out`.
  virtual void fields(std::vector<sf::cpu::NamedArray>& out) { (void)out; }
  // Its stats columns (Diagnostics::extra), appended.
  virtual void diagnose(sf::cpu::Diagnostics& d) { (void)d; }
  // Draws over the picture, whatever it shows (an obstacle's outline), blended.
  virtual void drawOver() {}
};

// Effects a later chapter adds to the liquid (chapter 07: "obstacles"), after chapter 05's own:
// their specs, how to build each into the solver, the particle attributes they need (made with
// the particle set), and a filter of the seeded particles (positions, velocities; N x 2 each)
// run before they are uploaded (it may remove some). Empty: chapter 05 alone.
struct LiquidEffects {
  std::vector<sf::app::EffectSpec> specs;
  std::function<std::unique_ptr<LiquidEffect>(const std::string&, PicFlip&)> make;
  std::vector<sf::gl::ParticleQuantity> attributes;
  std::function<void(Points&, Points&)> filterSeeds;
};

// The band surgeFront looks in for the stats column front_x: a quarter of the dam break's a = 0.25.
constexpr double kFrontBand = 0.0625;

class PicFlip final : public sf::app::GridSolver {
 public:
  // Throws sf::app::UsageError for a shape outside the box, more particles than the buffer,
  // a manual dt <= 0, or a splat method the context lacks.
  // `extra`: a later chapter's effects (they run when switched on, like chapter 05's own).
  explicit PicFlip(const sf::app::Setup& setup, LiquidEffects extra = {});
  ~PicFlip() override;

  sf::gl::ColormapUse draw() override;
  // display = look: "look blur x", "look blur y", "look depth", "look shade" (the panel's
  // "Picture"); nullptr for the diagnostic views, and before the look is first drawn.
  sf::gl::PassList* picturePasses() override;
  // The liquid's density as the picture shows it (channel 0): the look's smoothed one when the
  // look is drawn, else the splat's grid. Chapter 07's obstacles draw the contact line from it.
  const sf::gl::Field& pictureDensity() const;
  // "density", "u", "v", "weight" (the splat's grid, [y, x]), "u_new", "v_new" (u^{n+1}),
  // "particles_x", "particles_u" ([N, 2]: domain units, domain/s), then the effects'.
  std::vector<sf::cpu::NamedArray> fields() override;
  // mass = sum rho dx^2 of the splat (rho_walls not counted). Extra columns: particles,
  // particles_in_domain, particles_per_cell_max; rho0 (in use); sound_speed (c at rho0, domain/s);
  // dt_acoustic, dt_advective (chapter 02's limits, s); particle_kinetic_energy (1/2 m sum
  // |u_p|^2), potential_energy (m g sum y_p); front_x (surgeFront, kFrontBand); the effects'.
  sf::cpu::Diagnostics diagnose() override;
  void paint(const sf::app::Brush& brush) override;  // drag pushes the particles under the brush
  std::string mouseHelp() const override { return "left-drag pushes the liquid"; }
  // The particle count, the grid, the splat method, r, the sound speed c and dt ("... on 256^2,
  // splat rasterizer, r = 0.05, c = ... domain/s, dt = auto ... s"), when an emitter filled the
  // buffer at which step and time it stopped, and a refused method switch.
  std::string status() const override;
  // stiffness = realtime: dt = auto's rule with k put in; the floor's speed a fall through the domain.
  sf::app::StiffnessModel stiffness() const override;
  // Live: a change that takes a manual dt the liquid ran within its acoustic limit dx/c beyond it
  // (k or gamma raised, dt itself); a run started beyond it is the learner's, not refused.
  std::string refuseLive(const sf::app::Registry& params) const override;

  // For tests and the benchmark.
  sf::gl::ParticleSet& particles() { return particles_; }
  // Replaces the particles (N x 2 each); a buffer too small grows, up to max_particles
  // (std::invalid_argument beyond).
  void setParticles(const Points& positions, const Points& velocities);
  splatting::Splatter& splatter() { return splatter_; }
  GridState readGrid() const;        // the splat's grid of this step (u^n)
  Velocity readNewVelocity() const;  // u^{n+1} of this step (walls and projection applied)
  Grid wallDensity() const;          // rho_walls as uploaded (zero when wall_density is off)
  float mass() const;                // liquidMass for the parameters now
  float restDensity() const { return rho0_; }
  Forces forces() const;             // as the parameters say now
  bool emitterFull() const { return fullAtStep_ >= 0; }
  size_t textureBytes() const;

  // What an effect of a later chapter works with.
  const sf::app::Registry& params() const { return params_; }
  const sf::gl::ShaderLibrary& shaders() const { return shaders_; }
  sf::gl::PingPong& velocityNew() { return velocityNew_; }  // u^{n+1}, after the forces and walls
  // A density the forces add to rho + rho_walls (channel `channel` of `field`, n x n; its
  // gradient by the forces' centred differences), and the dt limits' (acousticDensity); nullptr:
  // none. The dt limits read it back once, then again only after extraDensityChanged: the
  // effect that draws it says when it did.
  void setExtraDensity(const sf::gl::Field* field, int channel);
  void extraDensityChanged() { extraChanged_ = true; }
  long extraDensityReads() const { return extraReads_; }  // read-backs so far (tests)
  // The fastest boundary (domain/s): the advective limit takes max(max|u|, speed).
  void setBoundarySpeed(double speed) { boundarySpeed_ = speed; }

 private:
  class WallDensityEffect;
  class ProjectionEffect;
  class EmitterEffect;
  void buildStep();         // the pass list, from the effects and the splat method
  void beforeStep() override;  // the splat method's live switch
  std::vector<sf::gl::Program*> morePrograms() override;  // the Splatter's and the effects'
  // The solver's own passes (buildStep names them).
  void limitDt();           // "dt limits": dt = auto from the last splat's grid, or manual
  void applyForces();       // "forces": u^{n+1} from u^n
  void applyWalls();        // "walls": chapter 02's pass on u^{n+1}
  void blendGridIntoParticles();  // "blend": blendParticles below
  void moveThroughGrid();         // "move": moveParticles below
  void measureLimits();     // maxSpeed_, maxDensity_ from the splat's grid (and rho_walls, the extra density)
  double chooseDt() const;  // auto: safety x the smallest limit; manual: the dt parameter
  double limitSpeed() const;  // the advective limit's speed: max(max|u|, the boundary speed)
  Forces forcesOf(const sf::app::Registry& params) const;  // forces() for these parameters
  double manualLimit(const sf::app::Registry& params) const;  // the acoustic limit a manual dt must keep
  sf::gl::ColormapUse drawPicture();       // what `display` asks for (draw() adds the effects' drawOver)
  // display = look: its picture passes (buildPicture, in pic_flip.cpp's look section) and their parts.
  sf::gl::ColormapUse drawLook();
  void buildPicture();
  void blurForLook(sf::gl::Field& out, const sf::gl::Field& source, int x, int y);
  void measureLookDepth();
  void shadeLook();
  splatting::SplatOptions splatOptions() const;
  sf::gl::Program& program(sf::gl::Program& p, const sf::gl::ProgramSources& sources);  // built when first used
  void addParticles(const Points& positions, const Points& velocities);  // the emitter's, within capacity

  splatting::AtomicsSupport atomics_;
  splatting::Method method_ = splatting::Method::Rasterizer;
  std::vector<Emitter> emitters_;  // the scene's [[emitter]]s
  std::vector<double> owed_;       // each emitter's fraction of a particle carried to the next step
  std::uint64_t rng_ = 1;          // the emitters' generator (from --seed)
  long fullAtStep_ = -1;
  double fullAtTime_ = 0;
  float rho0_ = 1;
  double maxSpeed_ = 0, maxDensity_ = 0;  // of the splat's grid (maxDensity_: acousticDensity), for dt = auto
  bool withinLimits_ = true;              // the last step's dt was within the acoustic limit (refuseLive)
  std::string notice_;                    // a live method switch that was refused, for status()
  sf::gl::ParticleSet particles_;
  splatting::Splatter splatter_;
  sf::gl::PingPong velocityNew_;          // "velocity new": u^{n+1}
  const sf::gl::Field* walls_ = nullptr;  // the wall_density effect's field, when it runs
  const Grid* wallGrid_ = nullptr;        // and its values on the CPU (what was uploaded)
  const sf::gl::Field* extra_ = nullptr;  // setExtraDensity's field, and its channel
  int extraChannel_ = 0;
  Grid extraGrid_;                        // its values as last read back
  bool extraChanged_ = false;             // redrawn since
  long extraReads_ = 0;
  double boundarySpeed_ = 0;              // setBoundarySpeed's
  std::vector<sf::gl::ParticleQuantity> attributes_;  // the particle set's, from the effects
  sf::gl::Field speed_;                   // display = speed only
  sf::gl::Program forces_, wallsPass_, blend_, move_, push_, points_, speedPass_, surface_, display_;
  // display = look only: "look surface" (the x blur's, then (rho, grad rho, depth)), "look smoothed"
  // (after the y blur), the picture passes, their programs and the framebuffer they end in.
  sf::gl::Field lookRough_, lookSmooth_;
  sf::gl::PassList picture_;
  sf::gl::Program lookBlur_, lookDepth_, look_;
  GLint callerFramebuffer_ = 0, callerViewport_[4] = {0, 0, 1, 1};
  std::vector<std::string> effectNames_;
  LiquidEffects extraEffects_;
  std::vector<std::unique_ptr<LiquidEffect>> effects_;
};

// The particle passes, shared with chapter 06 (whose particles carry a height that rides along):
// a transform-feedback program of `vertex` writing newPosition and newVelocity (the quantities it
// does not write are copied over), with the walls' gap as the CPU twin has it (WALL_GAP); and the
// blend (picFlipBlend of the splat's grid u^n and u^{n+1}) and move (moveParticle through u^{n+1})
// passes as they run each step, cells = n.
sf::gl::ProgramSources particlePass(const char* vertex);
// The forces pass's uniforms that say the force law (u_pressure, u_k, u_rho0, u_gamma,
// u_pressureClamp, u_gravity) and the step (u_dt, u_dx), for the program in use: chapter 05's
// forces.frag and chapter 08's liquid3d_forces.frag read the same ones.
void setForceLaw(const sf::gl::Program& forces, const Forces& f, float dt, float dx);
void blendParticles(const sf::gl::Program& blend, sf::gl::ParticleSet& particles, const sf::gl::Field& grid,
                    const sf::gl::Field& velocityNew, float cells, float r);
void moveParticles(const sf::gl::Program& move, sf::gl::ParticleSet& particles, const sf::gl::Field& velocityNew, float dt,
                   float cells, int integrator);

// For main.cpp and the tests: the chapter as the framework runs it.
sf::app::Chapter chapter();

}  // namespace pic_flip
