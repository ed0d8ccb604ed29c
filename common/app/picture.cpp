#include "app/picture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <regex>

#include <imgui.h>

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

// ---- the bar's font --------------------------------------------------------------------------

// ρ in the style of ProggyClean's lowercase (its 'p' with a round top): 5 x 9 pixels placed as
// that font places 'p' (1 pixel in, 5 below the line's top), 7 across.
struct ExtraGlyph {
  ImWchar code;
  const char* rows[9];
};
const ExtraGlyph kExtraGlyphs[] = {
    {0x03C1, {".###.", "#...#", "#...#", "#...#", "#...#", "####.", "#....", "#....", "#...."}},
};
constexpr int kGlyphWidth = 5, kGlyphHeight = 9, kGlyphLeft = 1, kGlyphTop = 5, kGlyphAdvance = 7;

// The font, built once: ImGui's atlas works without an ImGui context.
struct LabelFont {
  ImFontAtlas atlas;
  ImFont* font = nullptr;
  unsigned char* pixels = nullptr;
  int width = 0, height = 0;
  LabelFont() {
    font = atlas.AddFontDefault();
    std::vector<int> rects;
    addLabelGlyphs(atlas, font, rects);
    atlas.Build();
    paintLabelGlyphs(atlas, rects);
    atlas.GetTexDataAsAlpha8(&pixels, &width, &height);
  }
  static const LabelFont& get() {
    static const LabelFont f;
    return f;
  }
};

// UTF-8 to code points (what a label holds: ASCII and a few Greek letters); a malformed byte is
// taken as itself.
std::vector<unsigned> codePoints(const std::string& text) {
  std::vector<unsigned> out;
  for (size_t k = 0; k < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[k]);
    if (c >= 0xC0 && c < 0xE0 && k + 1 < text.size()) {
      out.push_back((c & 0x1Fu) << 6 | (static_cast<unsigned char>(text[k + 1]) & 0x3Fu));
      k += 2;
    } else if (c >= 0xE0 && c < 0xF0 && k + 2 < text.size()) {
      out.push_back((c & 0x0Fu) << 12 | (static_cast<unsigned char>(text[k + 1]) & 0x3Fu) << 6 |
                    (static_cast<unsigned char>(text[k + 2]) & 0x3Fu));
      k += 3;
    } else {
      out.push_back(c);
      k += 1;
    }
  }
  return out;
}

const ImFontGlyph* glyphOf(unsigned code) {
  const LabelFont& f = LabelFont::get();
  const ImFontGlyph* g = f.font->FindGlyphNoFallback(ImWchar(code));
  return g ? g : f.font->FindGlyph(ImWchar('?'));
}

// Draws `text` with its top-left corner at (x, yFromTop) through `set`, `scale` pixels per font pixel.
template <class Set>
void drawLabel(const std::string& text, int x, int yFromTop, int scale, Set set) {
  const LabelFont& f = LabelFont::get();
  float pen = 0;
  for (unsigned code : codePoints(text)) {
    const ImFontGlyph* g = glyphOf(code);
    const int u0 = int(std::lround(g->U0 * f.width)), v0 = int(std::lround(g->V0 * f.height));
    const int gw = int(std::lround((g->U1 - g->U0) * f.width)), gh = int(std::lround((g->V1 - g->V0) * f.height));
    for (int gy = 0; gy < gh; ++gy)
      for (int gx = 0; gx < gw; ++gx)
        if (f.pixels[size_t(v0 + gy) * f.width + u0 + gx] > 127)
          for (int dy = 0; dy < scale; ++dy)
            for (int dx = 0; dx < scale; ++dx)
              set(x + int(std::lround((pen + g->X0 + gx) * scale)) + dx, yFromTop + int(std::lround((g->Y0 + gy) * scale)) + dy);
    pen += g->AdvanceX;
  }
}

}  // namespace

void addLabelGlyphs(ImFontAtlas& atlas, ImFont* font, std::vector<int>& rects) {
  for (const ExtraGlyph& g : kExtraGlyphs)
    rects.push_back(atlas.AddCustomRectFontGlyph(font, g.code, kGlyphWidth, kGlyphHeight, float(kGlyphAdvance),
                                                 ImVec2(float(kGlyphLeft), float(kGlyphTop))));
}

void paintLabelGlyphs(ImFontAtlas& atlas, const std::vector<int>& rects) {
  unsigned char* pixels = nullptr;
  int width = 0, height = 0;
  atlas.GetTexDataAsAlpha8(&pixels, &width, &height);
  for (size_t k = 0; k < rects.size() && k < std::size(kExtraGlyphs); ++k) {
    const ImFontAtlasCustomRect* r = atlas.GetCustomRectByIndex(rects[k]);
    for (int y = 0; y < kGlyphHeight; ++y)
      for (int x = 0; x < kGlyphWidth; ++x)
        pixels[size_t(r->Y + y) * width + r->X + x] = kExtraGlyphs[k].rows[y][x] == '#' ? 255 : 0;
  }
}

int labelWidth(const std::string& text, int scale) {
  float pen = 0;
  for (unsigned code : codePoints(text)) pen += glyphOf(code)->AdvanceX;
  return int(std::lround(pen * scale));
}

// ---- the bar ---------------------------------------------------------------------------------

void appendColorbar(Picture& p, const std::vector<std::uint8_t>& bar, const ColorbarLegend& legend) {
  const int w = p.width;
  const int left = std::clamp(legend.left, 0, w), right = legend.right < 0 ? w : std::clamp(legend.right, left + 1, w);
  const int span = right - left;
  // Sizes grow with the picture, so that the labels stay readable next to a large figure.
  const int dot = std::max(2, w / 128);   // the bar's and the ticks' unit
  const int text = std::max(1, w / 320);  // screen pixels per font pixel
  const int line = kLabelLineHeight * text;
  const int gap = 3 * dot, barHeight = 6 * dot, tick = 2 * dot, margin = 2 * dot;
  // The name line; the range's source goes on the same line when it fits, else on its own.
  const std::string rangeText = legend.range.empty() ? "" : "range: " + legend.range;
  const bool oneLine = rangeText.empty() || labelWidth(legend.label, text) + labelWidth("   " + rangeText, text) <= span;
  const int nameLines = (legend.label.empty() && rangeText.empty()) ? 0 : oneLine ? 1 : 2;
  const int added = gap + barHeight + tick + line + nameLines * line + margin;
  // Rows are bottom-up: the new rows go first, the picture above them.
  std::vector<std::uint8_t> out(size_t(w) * (p.height + added) * 4, 255);
  std::copy(p.rgba.begin(), p.rgba.end(), out.begin() + size_t(w) * added * 4);
  auto set = [&](int x, int yFromTop, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    const int row = added - 1 - yFromTop;  // yFromTop: 0 is the row just under the picture
    if (x < 0 || x >= w || row < 0 || row >= added) return;
    std::uint8_t* px = &out[(size_t(row) * w + x) * 4];
    px[0] = r, px[1] = g, px[2] = b, px[3] = 255;
  };
  auto ink = [&](int x, int yFromTop) { set(x, yFromTop, 30, 30, 30); };
  for (int y = gap; y < gap + barHeight; ++y)
    for (int x = 0; x < span && 4 * x + 2 < int(bar.size()); ++x) set(left + x, y, bar[4 * x], bar[4 * x + 1], bar[4 * x + 2]);
  const int ticksAt[3] = {left, left + (span - dot) / 2, right - dot};
  for (int x : ticksAt)
    for (int y = gap + barHeight; y < gap + barHeight + tick; ++y)
      for (int d = 0; d < dot; ++d) set(x + d, y, 40, 40, 40);
  const float values[3] = {legend.min, 0.5f * (legend.min + legend.max), legend.max};
  const int numbersTop = gap + barHeight + tick;
  for (int k = 0; k < 3; ++k) {
    const std::string label = colorbarLabel(values[k]);
    const int textWidth = labelWidth(label, text);
    // The left label starts at the bar's left end, the right one ends at its right end, the middle one is centred.
    const int at = k == 0 ? left : k == 2 ? right - textWidth : ticksAt[1] + dot / 2 - textWidth / 2;
    drawLabel(label, at, numbersTop, text, ink);
  }
  const int nameTop = numbersTop + line;
  if (oneLine) {
    drawLabel(legend.label, left, nameTop, text, ink);
    if (!rangeText.empty()) drawLabel(rangeText, right - labelWidth(rangeText, text), nameTop, text, ink);
  } else {
    drawLabel(legend.label, left, nameTop, text, ink);
    drawLabel(rangeText, left, nameTop + line, text, ink);
  }
  p.height += added;
  p.rgba = std::move(out);
}

// ---- a range from the field ------------------------------------------------------------------

namespace {
// The q-quantile (0..1) of sorted values, linear between order statistics.
float quantile(const std::vector<float>& sorted, double q) {
  const double at = q * double(sorted.size() - 1);
  const size_t k = size_t(std::floor(at));
  if (k + 1 >= sorted.size()) return sorted.back();
  return float(sorted[k] + (at - double(k)) * (sorted[k + 1] - sorted[k]));
}
}  // namespace

ValueRange percentileRange(const float* values, size_t count, double fraction, bool symmetric) {
  std::vector<float> v;
  v.reserve(count);
  for (size_t k = 0; k < count; ++k)
    if (std::isfinite(values[k])) v.push_back(symmetric ? std::fabs(values[k]) : values[k]);
  if (v.empty()) return symmetric ? ValueRange{-1, 1} : ValueRange{0, 1};
  std::sort(v.begin(), v.end());
  if (symmetric) {
    // A field that is zero but in a few cells (a plume's first swirls) has p = 0: its largest
    // magnitude then, so that those cells still show.
    const float p = quantile(v, fraction) > 0 ? quantile(v, fraction) : v.back();
    return p > 0 ? ValueRange{-p, p} : ValueRange{-1, 1};
  }
  ValueRange r{quantile(v, 1 - fraction), quantile(v, fraction)};
  if (!(r.max > r.min)) r = {r.min - 0.5f, r.min + 0.5f};
  return r;
}

std::string percentileName(double fraction) {
  char text[16];
  std::snprintf(text, sizeof text, "p%g", 100 * fraction);
  return text;
}

}  // namespace sf::app
