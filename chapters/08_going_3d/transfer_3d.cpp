#include "transfer_3d.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace going3d {

Transfer3d::Transfer3d(const sf::gl::ShaderLibrary& shaders) {
  sf::gl::ProgramSources src;
  src.vertex = "08_going_3d/transfer3d_blend.vert";
  src.feedback = {"newPosition", "newVelocity"};
  blend_ = sf::gl::Program(shaders, src);
}

void Transfer3d::blend(sf::gl::ParticleSet& particles, const sf::gl::Field& gridBefore, const sf::gl::Field& velocityAfter, float r) {
  if (particles.dimensions() != 3)
    throw std::invalid_argument("the 3D transfer needs 3D particles; " + particles.spec().name + " has " +
                                std::to_string(particles.dimensions()) + " dimensions");
  blend_.use();
  blend_.texture("u_grid", 0, gridBefore.texture(), GL_TEXTURE_3D);
  blend_.texture("u_velocity", 1, velocityAfter.texture(), GL_TEXTURE_3D);
  blend_.set("u_cells", float(gridBefore.width()));
  blend_.set("u_r", r);
  particles.update(blend_);
}

void blend3d(const Points& x, Points& u, const Velocity3d& before, const Velocity3d& after, float r) {
  if (x.cols() != 3 || u.cols() != 3 || u.rows() != x.rows()) throw std::invalid_argument("blend3d: positions and velocities must be N x 3");
  const float n = float(before.u.nx);
  const Volume* was[3] = {&before.u, &before.v, &before.w};
  const Volume* now[3] = {&after.u, &after.v, &after.w};
  for (Eigen::Index p = 0; p < x.rows(); ++p) {
    const float cx = x(p, 0) * n, cy = x(p, 1) * n, cz = x(p, 2) * n;
    for (int a = 0; a < 3; ++a) {
      const float old = sampleTrilinear(*was[a], cx, cy, cz), updated = sampleTrilinear(*now[a], cx, cy, cz);
      const float pic = updated, flip = u(p, a) + (updated - old);
      u(p, a) = r * pic + (1.0f - r) * flip;
    }
  }
}

}  // namespace going3d
