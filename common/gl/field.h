// Fields: the course's simulation state lives in float textures, 2D or 3D, 1 to 4 channels,
// stored at half (fp16) or single (fp32) precision.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "cpu/grid.h"
#include "gl/gl.h"
#include "gl/handle.h"

namespace sf::gl {

enum class Precision { F16, F32 };
Precision parsePrecision(const std::string& s);  // "fp16" | "fp32"
const char* name(Precision p);
// The texture format a field of this kind is stored in, as OpenGL names it without GL_:
// "R32F", "RG16F", ... (the `format` column of --describe).
const char* formatName(int channels, Precision p);
// Bytes per texel of that format: 2 per channel in fp16, 4 in fp32.
int bytesPerTexel(int channels, Precision p);

// How the texture answers texture(): NEAREST leaves interpolation to the shader (explicit,
// exact bilinear from texelFetch, the default), LINEAR uses the hardware filter (faster, but
// about 8-bit weights on real GPUs).
enum class Filter { Nearest, Linear };

// A field or a particle set larger than this context's textures or this machine's memory can
// hold: refused before anything is allocated, naming the size it would need (bad input: exit 2).
struct LimitError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// Throws LimitError when `bytes` more of GPU memory would not fit in this machine's memory
// (llvmpipe's textures live there; a GPU's own memory is smaller still). `what` names them.
void checkMemory(size_t bytes, const std::string& what);

struct FieldSpec {
  int width = 1, height = 1, depth = 1;  // depth > 1 makes a 3D texture
  int channels = 1;                      // 1..4
  Precision precision = Precision::F32;
  Filter filter = Filter::Nearest;
  // What the field is called where a learner sees it (--describe, the texture-memory list):
  // "dye", "velocity", "density"... Fields of a PingPong share the name.
  std::string name;
};

class Field {
 public:
  Field() = default;
  explicit Field(const FieldSpec& spec);
  ~Field();
  Field(Field&& o) noexcept { *this = std::move(o); }
  Field& operator=(Field&& o) noexcept;
  Field(const Field&) = delete;
  Field& operator=(const Field&) = delete;

  const FieldSpec& spec() const { return spec_; }
  int width() const { return spec_.width; }
  int height() const { return spec_.height; }
  int depth() const { return spec_.depth; }
  int channels() const { return spec_.channels; }
  bool is3D() const { return spec_.depth > 1; }
  GLenum target() const { return is3D() ? GL_TEXTURE_3D : GL_TEXTURE_2D; }
  GLuint texture() const { return texture_; }
  size_t texelCount() const { return size_t(spec_.width) * spec_.height * spec_.depth; }
  // The GPU memory its texture takes (0 for an empty Field): texels times bytesPerTexel.
  size_t bytes() const { return texture_ ? texelCount() * size_t(bytesPerTexel(spec_.channels, spec_.precision)) : 0; }
  // Its place in the registry of live fields below (0 for an empty Field).
  std::uint64_t serial() const { return serial_; }

  // Interleaved texels, x fastest, then y, then z: texelCount() * channels() floats.
  void upload(const std::vector<float>& texels);
  std::vector<float> download() const;
  // 2D, one grid per channel (fewer grids leave the remaining channels at zero).
  void upload(const std::vector<const cpu::Grid*>& channels);
  void upload(const cpu::Grid& g) { upload(std::vector<const cpu::Grid*>{&g}); }
  cpu::Grid downloadChannel(int channel = 0) const;
  void fill(float r, float g = 0, float b = 0, float a = 0);
  void setFilter(Filter f);

  // Binds the field as image `unit` for a compute shader (GL 4.3): access is GL_READ_ONLY,
  // GL_WRITE_ONLY or GL_READ_WRITE; the shader's image format must match the field's.
  void bindImage(GLuint unit, GLenum access) const;

  // A framebuffer that renders into this field (all layers of a 3D field: layered rendering).
  GLuint framebuffer();
  // Binds framebuffer() and sets the viewport to the field.
  void bindAsTarget();

 private:
  FieldSpec spec_;
  GLuint texture_ = 0;
  Framebuffer framebuffer_;  // made when first rendered into
  std::uint64_t serial_ = 0;  // in the registry while texture_ is not 0
};

// The registry of live fields: every Field holding a texture, in the order the textures were
// made. A Field joins it when constructed, a move hands its place to the Field moved into, and
// destruction (or being moved over) leaves it. --describe lists a solver's fields from here and
// the tests check what a solver holds with it; it sees every Field of the process, of any context.
struct LiveField {
  std::string name;  // FieldSpec::name ("" when the code that made it gave none)
  int width = 0, height = 0, depth = 0, channels = 0;
  Precision precision = Precision::F32;
  const char* format = "";  // formatName(channels, precision)
  size_t bytes = 0;         // Field::bytes()
  std::uint64_t serial = 0; // the how-manieth texture made by a Field in this process (1, 2, ...)
};
std::vector<LiveField> liveFields();
// How many Field textures this process has made so far: the next one's serial is this plus 1.
// Two readings around a piece of code bracket the fields it made (app::Session does that).
std::uint64_t fieldsMadeSoFar();

// Two fields of the same spec: passes read one and write the other, then swap.
class PingPong {
 public:
  PingPong() = default;
  explicit PingPong(const FieldSpec& spec) : a_(spec), b_(spec) {}
  Field& read() { return flipped_ ? b_ : a_; }
  Field& write() { return flipped_ ? a_ : b_; }
  const Field& read() const { return flipped_ ? b_ : a_; }
  void swap() { flipped_ = !flipped_; }

 private:
  Field a_, b_;
  bool flipped_ = false;
};

}  // namespace sf::gl
