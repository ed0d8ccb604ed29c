#include "ray_caster_cpu.h"

#include <algorithm>
#include <cmath>

namespace going3d {

using Eigen::Vector3f;
using Eigen::Vector4f;
using sf::cpu::Volume;

Picture::Picture(int w, int h, const Vector4f& fill) : width(w), height(h), rgba(size_t(w) * h * 4) {
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) set(x, y, fill);
}

Vector4f Picture::at(int x, int y) const {
  x = std::clamp(x, 0, width - 1), y = std::clamp(y, 0, height - 1);
  const float* p = &rgba[(size_t(y) * width + x) * 4];
  return {p[0], p[1], p[2], p[3]};
}

void Picture::set(int x, int y, const Vector4f& v) {
  float* p = &rgba[(size_t(y) * width + x) * 4];
  for (int c = 0; c < 4; ++c) p[c] = v[c];
}

// ---- the ray and the volume ----

bool enterCube(const Ray& ray, float* t0, float* t1) {
  float enter = 0, leave = 1e30f;
  for (int a = 0; a < 3; ++a) {
    float d = ray.direction[a];
    if (std::abs(d) < 1e-8f) d = d < 0 ? -1e-8f : 1e-8f;  // a ray parallel to a face
    const float inv = 1.0f / d;
    const float ta = (0.0f - ray.origin[a]) * inv, tb = (1.0f - ray.origin[a]) * inv;
    enter = std::max(enter, std::min(ta, tb));
    leave = std::min(leave, std::max(ta, tb));
  }
  *t0 = enter, *t1 = leave;
  return leave > enter;
}

float sampleTrilinear(const Volume& v, const Vector3f& p) { return sf::cpu::sampleTrilinear(v, p.x(), p.y(), p.z()); }

float sampleAt(const Volume& v, const Vector3f& x) {
  return sampleTrilinear(v, Vector3f(x.x() * v.nx, x.y() * v.ny, x.z() * v.nz));
}

// ---- smoke ----

// [listing light-volume-cpu]
float lightMarch(const Volume& v, const Vector3f& x, const RenderSettings& s) {
  if (s.lightSteps == 0) return 1.0f;
  const Ray towardsLight{x, s.lightDirection()};
  float t0, t1;
  enterCube(towardsLight, &t0, &t1);
  const float h = (t1 - t0) / float(s.lightSteps);
  float depth = 0;
  for (int j = 0; j < s.lightSteps; ++j) depth += std::max(sampleAt(v, towardsLight.at(t0 + (float(j) + 0.5f) * h)), 0.0f);
  return std::exp(-s.sigma * depth * h);
}

Volume lightVolume(const Volume& v, const RenderSettings& s) {
  if (s.lightMethod == RenderSettings::LightMethod::Sweep) return lightSweep(v, s);
  Volume light(v.nx, v.ny, v.nz);
  for (int k = 0; k < v.nz; ++k)
    for (int j = 0; j < v.ny; ++j)
      for (int i = 0; i < v.nx; ++i)
        light(i, j, k) = lightMarch(v, Vector3f((i + 0.5f) / float(v.nx), (j + 0.5f) / float(v.ny), (k + 0.5f) / float(v.nz)), s);
  return light;
}
// [/listing]

std::array<int, 3> sweepAxes(const Vector3f& l) {
  int c = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(l[a]) > std::abs(l[c])) c = a;
  std::array<int, 3> axes{};
  int next = 0;
  for (int a = 0; a < 3; ++a)
    if (a != c) axes[size_t(next++)] = a;
  axes[2] = c;
  return axes;
}

namespace {
// Bilinear over the cell centres of an na x nb layer (x fastest) at (pa, pb) in cells, the cells
// beyond its edges clamped: lib/sampling.glsl's sampleBilinear.
float layerBilinear(const std::vector<float>& layer, int na, int nb, float pa, float pb) {
  const float qa = pa - 0.5f, qb = pb - 0.5f;
  const float ba = std::floor(qa), bb = std::floor(qb);
  const float fa = qa - ba, fb = qb - bb;
  auto at = [&](int i, int j) { return layer[size_t(std::clamp(j, 0, nb - 1)) * na + size_t(std::clamp(i, 0, na - 1))]; };
  const int i = int(ba), j = int(bb);
  const float lower = at(i, j) + fa * (at(i + 1, j) - at(i, j)), upper = at(i, j + 1) + fa * (at(i + 1, j + 1) - at(i, j + 1));
  return lower + fb * (upper - lower);
}
}  // namespace

// [listing light-sweep-cpu]
Volume lightSweep(const Volume& v, const RenderSettings& s) {
  const Vector3f l = s.lightDirection();
  const std::array<int, 3> axes = sweepAxes(l);
  const int n[3] = {v.nx, v.ny, v.nz};
  const int na = n[axes[0]], nb = n[axes[1]], nc = n[axes[2]];
  const float toNext = 1.0f / (float(nc) * std::abs(l[axes[2]]));
  Volume light(v.nx, v.ny, v.nz);
  std::vector<float> previous(size_t(na) * nb, 1.0f), current(previous.size());
  for (int layer = 0; layer < nc; ++layer) {  // from the layer nearest the light
    const int r = l[axes[2]] > 0 ? nc - 1 - layer : layer;
    for (int q = 0; q < nb; ++q)
      for (int p = 0; p < na; ++p) {
        int cell[3];
        cell[axes[0]] = p, cell[axes[1]] = q, cell[axes[2]] = r;
        const Vector3f x((cell[0] + 0.5f) / float(v.nx), (cell[1] + 0.5f) / float(v.ny), (cell[2] + 0.5f) / float(v.nz));
        float t0, t1;
        enterCube(Ray{x, l}, &t0, &t1);
        const Vector3f y = x + toNext * l;
        const float pa = y[axes[0]] * float(na), pb = y[axes[1]] * float(nb);  // in the layer's cells
        float T = 1, segment = t1;  // from outside the cube, straight to its exit
        if (t1 > toNext && pa >= 0.5f && pa <= na - 0.5f && pb >= 0.5f && pb <= nb - 0.5f) {
          segment = toNext;  // from the layer before, between its cell centres
          T = layerBilinear(previous, na, nb, pa, pb);
        }
        T *= std::exp(-s.sigma * std::max(sampleAt(v, x + 0.5f * segment * l), 0.0f) * segment);
        current[size_t(q) * na + p] = T;
        light(cell[0], cell[1], cell[2]) = T;
      }
    std::swap(previous, current);
  }
  return light;
}
// [/listing]

// [listing composite-cpu]
bool compositeFrontToBack(Vector3f& colour, float& transmittance, float alpha, const Vector3f& emitted) {
  colour += transmittance * alpha * emitted;
  transmittance *= 1 - alpha;
  return transmittance >= kOpaque;
}
// [/listing]

namespace {

// The march of castSmoke with the light at each sample given by `lightAt`.
template <class LightAt>
Vector4f marchSmoke(const Volume& v, const Ray& ray, const RenderSettings& s, const Composite& composite, LightAt lightAt) {
  Vector3f colour = Vector3f::Zero();
  float transmittance = 1;
  float t0, t1;
  if (enterCube(ray, &t0, &t1)) {
    const float h = (t1 - t0) / float(s.steps);
    for (int i = 0; i < s.steps; ++i) {
      const Vector3f x = ray.at(t0 + (float(i) + 0.5f) * h);
      const float rho = std::max(sampleAt(v, x), 0.0f);
      if (rho <= 0) continue;
      const float alpha = 1 - std::exp(-s.sigma * rho * h);
      const Vector3f lit = Vector3f::Constant(s.ambient) + s.lightColour * lightAt(x);
      const Vector3f emitted = s.smokeColour.cwiseProduct(lit);
      if (!composite(colour, transmittance, alpha, emitted)) break;
    }
  }
  const Vector3f rgb = colour + transmittance * s.background;
  return {rgb.x(), rgb.y(), rgb.z(), 1 - transmittance};
}

}  // namespace

Vector4f castSmoke(const Volume& v, const Volume& light, const Ray& ray, const RenderSettings& s, const Composite& composite) {
  return marchSmoke(v, ray, s, composite, [&](const Vector3f& x) { return s.lightSteps == 0 ? 1.0f : sampleAt(light, x); });
}

Vector4f castSmoke(const Volume& v, const Ray& ray, const RenderSettings& s, const Composite& composite) {
  return castSmoke(v, s.lightSteps == 0 ? Volume() : lightVolume(v, s), ray, s, composite);
}

Vector4f castSmokeLitByMarch(const Volume& v, const Ray& ray, const RenderSettings& s) {
  return marchSmoke(v, ray, s, compositeFrontToBack, [&](const Vector3f& x) { return lightMarch(v, x, s); });
}

// ---- liquid ----

namespace {

Vector3f surfaceNormal(const Volume& v, const Vector3f& x, const Vector3f& d) {
  const Vector3f p(x.x() * v.nx, x.y() * v.ny, x.z() * v.nz);
  Vector3f g;
  for (int a = 0; a < 3; ++a) {
    const Vector3f e = Vector3f::Unit(a);
    g[a] = sampleTrilinear(v, p + e) - sampleTrilinear(v, p - e);
  }
  return g.squaredNorm() > 1e-20f ? Vector3f(-g.normalized()) : Vector3f(-d);
}

Vector3f shade(const Volume& v, const Vector3f& x, const Vector3f& d, const RenderSettings& s) {
  const Vector3f n = surfaceNormal(v, x, d);
  const float diffuse = std::max(n.dot(s.lightDirection()), 0.0f);
  const Vector3f base = s.liquidColour.cwiseProduct(Vector3f::Constant(s.ambient) + diffuse * s.lightColour);
  const float facing = std::clamp(n.dot(-d), 0.0f, 1.0f);
  const float fresnel = s.fresnelF0 + (1 - s.fresnelF0) * std::pow(1 - facing, 5.0f);
  const Vector3f r = d - 2 * n.dot(d) * n;
  const Vector3f environment = s.horizon + std::clamp(r.y(), 0.0f, 1.0f) * (s.zenith - s.horizon);
  return base + fresnel * (environment - base);
}

// [listing solids-cpu]
// The nearer of the solids at x and its colour (phi = 1e30 where the scene has none).
SolidSample nearestSolid(const Solids& solids, const Vector3f& x, const RenderSettings& s, Vector3f* colour) {
  SolidSample nearest;
  *colour = s.terrainColour;
  if (solids.terrain) nearest = solids.terrain(x);
  if (solids.stone) {
    const SolidSample b = solids.stone(x);
    if (b.phi < nearest.phi) nearest = b, *colour = s.stoneColour;
  }
  return nearest;
}

float solidDistance(const Solids& solids, const Vector3f& x, const RenderSettings& s) {
  Vector3f colour;
  return nearestSolid(solids, x, s, &colour).phi;
}

Vector3f shadeSolid(const Solids& solids, const Vector3f& x, const RenderSettings& s) {
  Vector3f colour;
  const Vector3f n = nearestSolid(solids, x, s, &colour).normal;
  const float diffuse = std::max(n.dot(s.lightDirection()), 0.0f);
  return colour.cwiseProduct(Vector3f::Constant(s.ambient) + diffuse * s.lightColour);
}
// [/listing]

}  // namespace

Vector4f castLiquid(const Volume& v, const Ray& ray, const RenderSettings& s, const Solids& solids) {
  auto inside = [&](const Vector3f& x) { return sampleAt(v, x) >= s.isoLevel || solidDistance(solids, x, s) < 0; };
  float t0, t1;
  if (enterCube(ray, &t0, &t1)) {
    const float h = (t1 - t0) / float(s.steps);
    bool hit = inside(ray.at(t0));  // inside at the entry: the wall is the surface
    float tHit = t0, tInside = t0;
    for (int i = 1; i <= s.steps && !hit; ++i) {
      const float t = t0 + float(i) * h;
      if (inside(ray.at(t))) {
        float below = t - h, above = t;
        for (int b = 0; b < s.bisections; ++b) {
          const float middle = 0.5f * (below + above);
          const Vector3f m = ray.at(middle);
          if (sampleAt(v, m) >= s.isoLevel || solidDistance(solids, m, s) < 0) above = middle;
          else below = middle;
        }
        tHit = 0.5f * (below + above);
        tInside = above;
        hit = true;
      }
    }
    if (hit) {
      const bool solid = solidDistance(solids, ray.at(tInside), s) < 0;
      const Vector3f rgb = solid ? shadeSolid(solids, ray.at(tHit), s) : shade(v, ray.at(tHit), ray.direction, s);
      return {rgb.x(), rgb.y(), rgb.z(), 1};
    }
  }
  return {s.background.x(), s.background.y(), s.background.z(), 0};
}

// ---- FXAA ----

float luma(const Vector4f& c) { return 0.299f * c.x() + 0.587f * c.y() + 0.114f * c.z(); }

namespace {

// Bilinear over the pixel centres at p (in pixels), pixels beyond the picture clamped.
Vector4f sampleBilinear(const Picture& in, float px, float py) {
  const float qx = px - 0.5f, qy = py - 0.5f;
  const float bx = std::floor(qx), by = std::floor(qy);
  const float fx = qx - bx, fy = qy - by;
  const int i = int(bx), j = int(by);
  const Vector4f a = in.at(i, j), b = in.at(i + 1, j), d = in.at(i, j + 1), e = in.at(i + 1, j + 1);
  const Vector4f lower = a + fx * (b - a), upper = d + fx * (e - d);
  return lower + fy * (upper - lower);
}

}  // namespace

Vector4f fxaaPixel(const Picture& in, int x, int y) {
  auto lumaAt = [&](int i, int j) { return luma(in.at(i, j)); };
  const Vector4f colour = in.at(x, y);
  const float m = luma(colour);
  const float n = lumaAt(x, y + 1), s = lumaAt(x, y - 1), e = lumaAt(x + 1, y), w = lumaAt(x - 1, y);
  const float hi = std::max({n, s, e, w, m}), lo = std::min({n, s, e, w, m});
  const float range = hi - lo;
  if (range < std::max(kFxaaContrastMin, kFxaaContrast * hi)) return colour;
  const float ne = lumaAt(x + 1, y + 1), nw = lumaAt(x - 1, y + 1), se = lumaAt(x + 1, y - 1), sw = lumaAt(x - 1, y - 1);

  const float average = (2 * (n + s + e + w) + ne + nw + se + sw) / 12;
  float subpix = std::clamp(std::abs(average - m) / range, 0.0f, 1.0f);
  subpix = (3 - 2 * subpix) * subpix * subpix;
  subpix = subpix * subpix * kFxaaSubpix;

  // A horizontal edge: luma changes more along y than along x.
  const float acrossY = 2 * std::abs(n + s - 2 * m) + std::abs(ne + se - 2 * e) + std::abs(nw + sw - 2 * w);
  const float acrossX = 2 * std::abs(e + w - 2 * m) + std::abs(ne + nw - 2 * n) + std::abs(se + sw - 2 * s);
  const bool horizontal = acrossY >= acrossX;
  Eigen::Vector2f across = horizontal ? Eigen::Vector2f(0, 1) : Eigen::Vector2f(1, 0);
  const Eigen::Vector2f along = horizontal ? Eigen::Vector2f(1, 0) : Eigen::Vector2f(0, 1);
  const float below = horizontal ? s : w, above = horizontal ? n : e;
  float other = above, edgeStep = std::abs(above - m);
  if (std::abs(below - m) >= edgeStep) across = -across, other = below, edgeStep = std::abs(below - m);
  const float edgeLuma = 0.5f * (m + other), enough = 0.25f * edgeStep;

  const Eigen::Vector2f centre(x + 0.5f, y + 0.5f), onEdge = centre + 0.5f * across;
  auto lumaOn = [&](const Eigen::Vector2f& p) { return luma(sampleBilinear(in, p.x(), p.y())); };
  float deltaNeg = 0, deltaPos = 0;
  int distNeg = kFxaaSearch, distPos = kFxaaSearch;
  bool doneNeg = false, donePos = false;
  for (int i = 1; i <= kFxaaSearch && !(doneNeg && donePos); ++i) {
    if (!doneNeg) {
      deltaNeg = lumaOn(onEdge - float(i) * along) - edgeLuma;
      if (std::abs(deltaNeg) >= enough) doneNeg = true, distNeg = i;
    }
    if (!donePos) {
      deltaPos = lumaOn(onEdge + float(i) * along) - edgeLuma;
      if (std::abs(deltaPos) >= enough) donePos = true, distPos = i;
    }
  }
  const float nearer = float(std::min(distNeg, distPos));
  const float nearerDelta = distNeg < distPos ? deltaNeg : deltaPos;
  const bool turnsRight = (nearerDelta < 0) != (m - edgeLuma < 0);
  float offset = turnsRight ? 0.5f - nearer / float(distNeg + distPos) : 0.0f;
  offset = std::max(offset, subpix);
  const Eigen::Vector2f p = centre + offset * across;
  return sampleBilinear(in, p.x(), p.y());
}

Picture fxaa(const Picture& in) {
  Picture out(in.width, in.height);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) out.set(x, y, fxaaPixel(in, x, y));
  return out;
}

}  // namespace going3d
