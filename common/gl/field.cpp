#include "gl/field.h"

#include <unistd.h>

#include <algorithm>
#include <mutex>
#include <stdexcept>

#include "gl/context.h"

namespace sf::gl {

Precision parsePrecision(const std::string& s) {
  if (s == "fp16") return Precision::F16;
  if (s == "fp32") return Precision::F32;
  throw std::invalid_argument("precision must be fp16 or fp32, not '" + s + "'");
}

const char* name(Precision p) { return p == Precision::F16 ? "fp16" : "fp32"; }

const char* formatName(int channels, Precision p) {
  static const char* const f16[] = {"R16F", "RG16F", "RGB16F", "RGBA16F"};
  static const char* const f32[] = {"R32F", "RG32F", "RGB32F", "RGBA32F"};
  if (channels < 1 || channels > 4) throw std::invalid_argument("a field has 1 to 4 channels");
  return (p == Precision::F16 ? f16 : f32)[channels - 1];
}

int bytesPerTexel(int channels, Precision p) { return channels * (p == Precision::F16 ? 2 : 4); }

namespace {
// The registry (see field.h): the Field objects that hold a texture, in the order of their serials.
// Fields are made and destroyed on the thread of their GL context; the lock keeps the list whole
// should two threads with two contexts ever make fields at once.
std::mutex registryMutex;
std::vector<const Field*>& registry() {
  static std::vector<const Field*> fields;
  return fields;
}
std::uint64_t madeSoFar = 0;

void forget(const Field* f) {
  auto& r = registry();
  r.erase(std::remove(r.begin(), r.end(), f), r.end());
}
}  // namespace

std::vector<LiveField> liveFields() {
  std::lock_guard<std::mutex> lock(registryMutex);
  std::vector<LiveField> out;
  for (const Field* f : registry()) {
    const FieldSpec& s = f->spec();
    out.push_back({s.name, s.width, s.height, s.depth, s.channels, s.precision, formatName(s.channels, s.precision), f->bytes(),
                   f->serial()});
  }
  return out;
}

std::uint64_t fieldsMadeSoFar() {
  std::lock_guard<std::mutex> lock(registryMutex);
  return madeSoFar;
}

namespace {
GLenum internalFormat(int channels, Precision p) {
  static const GLenum f16[] = {GL_R16F, GL_RG16F, GL_RGB16F, GL_RGBA16F};
  static const GLenum f32[] = {GL_R32F, GL_RG32F, GL_RGB32F, GL_RGBA32F};
  return (p == Precision::F16 ? f16 : f32)[channels - 1];
}
GLenum pixelFormat(int channels) {
  static const GLenum f[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
  return f[channels - 1];
}
}  // namespace

void checkMemory(size_t bytes, const std::string& what) {
  const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || pageSize <= 0) return;  // unknown: the driver will say
  const double machine = double(pages) * double(pageSize), mib = 1024.0 * 1024.0;
  if (double(bytes) > 0.5 * machine)
    throw LimitError(what + " would need " + std::to_string(long(double(bytes) / mib)) + " MiB, more than half of this machine's " +
                     std::to_string(long(machine / mib)) + " MiB: choose a smaller size");
}

Field::Field(const FieldSpec& spec) : spec_(spec) {
  if (spec.channels < 1 || spec.channels > 4) throw std::invalid_argument("a field has 1 to 4 channels");
  if (spec.width < 1 || spec.height < 1 || spec.depth < 1) throw std::invalid_argument("a field needs a positive size");
  const std::string what = "the field '" + (spec.name.empty() ? std::string("(unnamed)") : spec.name) + "' of " +
                           std::to_string(spec.width) + " x " + std::to_string(spec.height) +
                           (spec.depth > 1 ? " x " + std::to_string(spec.depth) : std::string()) + " cells";
  GLint largest = 0;
  glGetIntegerv(spec.depth > 1 ? GL_MAX_3D_TEXTURE_SIZE : GL_MAX_TEXTURE_SIZE, &largest);
  if (largest > 0 && std::max({spec.width, spec.height, spec.depth}) > largest)
    throw LimitError(what + " is larger than this context's textures: at most " + std::to_string(largest) + " cells a side" +
                     (spec.depth > 1 ? " in 3D" : ""));
  checkMemory(size_t(spec.width) * size_t(spec.height) * size_t(spec.depth) * size_t(spec.channels) *
                  (spec.precision == Precision::F16 ? 2 : 4),
              what);
  glGenTextures(1, &texture_);
  const GLenum t = target();
  glBindTexture(t, texture_);
  const GLenum fmt = internalFormat(spec.channels, spec.precision);
  if (is3D())
    glTexImage3D(t, 0, fmt, spec.width, spec.height, spec.depth, 0, pixelFormat(spec.channels), GL_FLOAT, nullptr);
  else
    glTexImage2D(t, 0, fmt, spec.width, spec.height, 0, pixelFormat(spec.channels), GL_FLOAT, nullptr);
  // Clamp at the border: sampling outside the grid sees the edge cell (a zero-gradient wall).
  glTexParameteri(t, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(t, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(t, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  setFilter(spec.filter);
  fill(0, 0, 0, 0);
  checkError("Field()");
  std::lock_guard<std::mutex> lock(registryMutex);
  serial_ = ++madeSoFar;
  registry().push_back(this);
}

Field::~Field() {
  if (texture_) {
    glDeleteTextures(1, &texture_);
    std::lock_guard<std::mutex> lock(registryMutex);
    forget(this);
  }
}

Field& Field::operator=(Field&& o) noexcept {
  if (this != &o) {
    std::lock_guard<std::mutex> lock(registryMutex);
    if (texture_) {
      glDeleteTextures(1, &texture_);
      forget(this);  // the texture this field held is gone
    }
    spec_ = o.spec_;
    texture_ = std::exchange(o.texture_, 0);
    framebuffer_ = std::move(o.framebuffer_);
    serial_ = std::exchange(o.serial_, 0);
    // The texture moved here keeps its place in the registry, now under this Field.
    if (texture_) std::replace(registry().begin(), registry().end(), static_cast<const Field*>(&o), static_cast<const Field*>(this));
  }
  return *this;
}

void Field::setFilter(Filter f) {
  spec_.filter = f;
  const GLint mode = f == Filter::Linear ? GL_LINEAR : GL_NEAREST;
  glBindTexture(target(), texture_);
  glTexParameteri(target(), GL_TEXTURE_MIN_FILTER, mode);
  glTexParameteri(target(), GL_TEXTURE_MAG_FILTER, mode);
}

void Field::upload(const std::vector<float>& texels) {
  if (texels.size() != texelCount() * spec_.channels)
    throw std::invalid_argument("Field::upload: expected " + std::to_string(texelCount() * spec_.channels) +
                                " floats, got " + std::to_string(texels.size()));
  glBindTexture(target(), texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (is3D())
    glTexSubImage3D(target(), 0, 0, 0, 0, spec_.width, spec_.height, spec_.depth, pixelFormat(spec_.channels), GL_FLOAT, texels.data());
  else
    glTexSubImage2D(target(), 0, 0, 0, spec_.width, spec_.height, pixelFormat(spec_.channels), GL_FLOAT, texels.data());
  checkError("Field::upload");
}

std::vector<float> Field::download() const {
  std::vector<float> out(texelCount() * spec_.channels);
  glBindTexture(target(), texture_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(target(), 0, pixelFormat(spec_.channels), GL_FLOAT, out.data());
  checkError("Field::download");
  return out;
}

void Field::upload(const std::vector<const cpu::Grid*>& grids) {
  if (is3D()) throw std::invalid_argument("Field::upload(grids) is for 2D fields");
  if (grids.empty() || int(grids.size()) > spec_.channels) throw std::invalid_argument("Field::upload: wrong channel count");
  for (const auto* g : grids)
    if (g->rows() != spec_.height || g->cols() != spec_.width)
      throw std::invalid_argument("Field::upload: grid is " + std::to_string(g->cols()) + "x" + std::to_string(g->rows()) +
                                  ", field is " + std::to_string(spec_.width) + "x" + std::to_string(spec_.height));
  std::vector<const cpu::Grid*> all = grids;
  cpu::Grid zero;
  if (int(all.size()) < spec_.channels) {
    zero = cpu::Grid::Zero(spec_.height, spec_.width);
    while (int(all.size()) < spec_.channels) all.push_back(&zero);
  }
  upload(cpu::interleave(all));
}

cpu::Grid Field::downloadChannel(int channel) const {
  if (is3D()) throw std::invalid_argument("Field::downloadChannel is for 2D fields");
  return cpu::splitChannels(download(), spec_.width, spec_.height, spec_.channels).at(channel);
}

void Field::fill(float r, float g, float b, float a) {
  // Through the framebuffer (GL 3.0) rather than glClearTexImage (GL 4.4): the core path is 4.1.
  const float v[4] = {r, g, b, a};
  GLint previous = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer());
  glClearBufferfv(GL_COLOR, 0, v);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
}

void Field::bindImage(GLuint unit, GLenum access) const {
  glBindImageTexture(unit, texture_, 0, is3D() ? GL_TRUE : GL_FALSE, 0, access, internalFormat(spec_.channels, spec_.precision));
}

GLuint Field::framebuffer() {
  if (!framebuffer_) {
    framebuffer_ = Framebuffer::make();
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glFramebufferTexture(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, texture_, 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("a field cannot be rendered into (framebuffer incomplete)");
  }
  return framebuffer_.id();
}

void Field::bindAsTarget() {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer());
  glViewport(0, 0, spec_.width, spec_.height);
}

}  // namespace sf::gl
