#include "app/picture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <regex>

#include "app/errors.h"

namespace sf::app {

DomainRect parseDomainRect(const std::string& text, const std::string& flag) {
  static const std::regex number4(R"(\s*([-+0-9.eE]+)\s*,\s*([-+0-9.eE]+)\s*,\s*([-+0-9.eE]+)\s*,\s*([-+0-9.eE]+)\s*)");
  std::smatch m;
  double v[4];
  bool ok = std::regex_match(text, m, number4);
  for (int k = 0; ok && k < 4; ++k) {
    char* end = nullptr;
    const std::string s = m[k + 1];
    v[k] = std::strtod(s.c_str(), &end);
    ok = *end == '\0' && std::isfinite(v[k]);
  }
  if (!ok) throw UsageError(flag + " '" + text + "': expected x0,y0,x1,y1 in domain units (the domain is [0, 1] across), e.g. 0.25,0.5,0.75,1");
  if (!(v[0] < v[2] && v[1] < v[3])) throw UsageError(flag + " '" + text + "': needs x0 < x1 and y0 < y1");
  return {v[0], v[1], v[2], v[3]};
}

PixelRect pixelsOf(const DomainRect& r, int width, int height, double domainWidth, double domainHeight,
                   double pixelsPerUnit, const std::string& flag) {
  // A little slack for the domain's height, a product of rounded numbers (128 * (1 / 128)).
  const double slack = 1e-9;
  if (r.x0 < -slack || r.y0 < -slack || r.x1 > domainWidth + slack || r.y1 > domainHeight + slack) {
    char what[160];
    std::snprintf(what, sizeof what, "the rectangle leaves the domain [0, %g] x [0, %g]", domainWidth, domainHeight);
    throw UsageError(flag + ": " + what);
  }
  auto pixel = [&](double x, int limit) { return std::clamp(int(std::lround(x * pixelsPerUnit)), 0, limit); };
  // Rows are bottom-up, so y counts up like the domain's.
  const PixelRect p{pixel(r.x0, width), pixel(r.y0, height), pixel(r.x1, width), pixel(r.y1, height)};
  if (p.x1 <= p.x0 || p.y1 <= p.y0) throw UsageError(flag + ": the rectangle is less than a pixel across at this --scale");
  return p;
}

Picture crop(const Picture& picture, const DomainRect& r, double domainWidth, double domainHeight, double pixelsPerUnit,
             const std::string& flag) {
  const auto [x0, y0, x1, y1] = pixelsOf(r, picture.width, picture.height, domainWidth, domainHeight, pixelsPerUnit, flag);
  Picture out;
  out.width = x1 - x0;
  out.height = y1 - y0;
  out.rgba.resize(size_t(out.width) * out.height * 4);
  for (int y = 0; y < out.height; ++y)
    std::copy_n(&picture.rgba[(size_t(y0 + y) * picture.width + x0) * 4], size_t(out.width) * 4, &out.rgba[size_t(y) * out.width * 4]);
  return out;
}

std::string colorbarLabel(float value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", double(value));
  std::string s = text;  // "1e+03" -> "1e3", "1e-05" -> "1e-5"
  s = std::regex_replace(s, std::regex("e\\+?(-?)0*([0-9])"), "e$1$2");
  return s;
}

namespace {

// A 3 x 5 pixel font for the characters a number needs; each row is 3 bits, left bit first.
const char* glyph(char c) {
  switch (c) {
    case '0': return "\7\5\5\5\7";
    case '1': return "\2\6\2\2\7";
    case '2': return "\7\1\7\4\7";
    case '3': return "\7\1\7\1\7";
    case '4': return "\5\5\7\1\1";
    case '5': return "\7\4\7\1\7";
    case '6': return "\7\4\7\5\7";
    case '7': return "\7\1\1\1\1";
    case '8': return "\7\5\7\5\7";
    case '9': return "\7\5\7\1\7";
    case '.': return "\0\0\0\0\2";
    case '-': return "\0\0\7\0\0";
    case 'e': return "\0\7\7\4\7";
    case 'i': return "\2\0\2\2\2";  // "inf"
    case 'n': return "\0\6\5\5\5";
    case 'f': return "\3\2\7\2\2";
    case 'a': return "\0\7\1\7\7";  // "nan"
    default: return "\0\0\0\0\0";
  }
}

}  // namespace

void appendColorbar(Picture& p, const std::vector<std::uint8_t>& bar, float min, float max) {
  const int w = p.width;
  // Sizes grow with the picture, so that the labels stay readable next to a large figure.
  const int dot = std::max(2, w / 128);  // one font pixel
  const int gap = 3 * dot, barHeight = 6 * dot, tick = 2 * dot, textHeight = 5 * dot, margin = 2 * dot;
  const int added = gap + barHeight + tick + dot + textHeight + margin;
  // Rows are bottom-up: the new rows go first, the picture above them.
  std::vector<std::uint8_t> out(size_t(w) * (p.height + added) * 4, 255);
  std::copy(p.rgba.begin(), p.rgba.end(), out.begin() + size_t(w) * added * 4);
  auto set = [&](int x, int yFromTop, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    const int row = added - 1 - yFromTop;  // yFromTop: 0 is the row just under the picture
    if (x < 0 || x >= w || row < 0 || row >= added) return;
    std::uint8_t* px = &out[(size_t(row) * w + x) * 4];
    px[0] = r, px[1] = g, px[2] = b, px[3] = 255;
  };
  for (int y = gap; y < gap + barHeight; ++y)
    for (int x = 0; x < w; ++x) set(x, y, bar[4 * x], bar[4 * x + 1], bar[4 * x + 2]);
  const int ticksAt[3] = {0, (w - dot) / 2, w - dot};
  for (int x : ticksAt)
    for (int y = gap + barHeight; y < gap + barHeight + tick; ++y)
      for (int d = 0; d < dot; ++d) set(x + d, y, 40, 40, 40);
  const float values[3] = {min, 0.5f * (min + max), max};
  for (int k = 0; k < 3; ++k) {
    const std::string label = colorbarLabel(values[k]);
    const int textWidth = int(label.size()) * 4 * dot - dot;
    // The left label starts at the left edge, the right one ends at the right edge, the middle one is centred.
    const int left = k == 0 ? 0 : k == 2 ? w - textWidth : ticksAt[1] + dot / 2 - textWidth / 2;
    const int top = gap + barHeight + tick + dot;
    for (size_t c = 0; c < label.size(); ++c) {
      const char* rows = glyph(label[c]);
      for (int gy = 0; gy < 5; ++gy)
        for (int gx = 0; gx < 3; ++gx)
          if (rows[gy] >> (2 - gx) & 1)
            for (int dy = 0; dy < dot; ++dy)
              for (int dx = 0; dx < dot; ++dx) set(left + int(c) * 4 * dot + gx * dot + dx, top + gy * dot + dy, 30, 30, 30);
    }
  }
  p.height += added;
  p.rgba = std::move(out);
}

}  // namespace sf::app
