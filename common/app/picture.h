// What --png can add to the picture of the field: a crop to a part of the domain (to zoom on a
// small feature), and a colour bar under it that says which value each colour stands for. CPU
// work on RGBA pixels, rows bottom-up as OpenGL reads them and app::writePng takes them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

struct ImFontAtlas;
struct ImFont;

namespace sf::app {

struct Picture {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // rows bottom-up
};

// A rectangle of the domain, in domain units (the domain is [0, 1] across its width, y up).
struct DomainRect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// "x0,y0,x1,y1" -> rect; throws UsageError (exit 2) naming `flag` on anything else, or when
// x0 >= x1 or y0 >= y1.
DomainRect parseDomainRect(const std::string& text, const std::string& flag);

// The pixel columns [x0, x1) and rows [y0, y1) (bottom-up) of `rect` in a picture `width` x
// `height` of a domain `domainWidth` x `domainHeight` units drawn `pixelsPerUnit` pixels per
// unit; throws UsageError naming `flag` when the rectangle leaves the domain or is under a pixel.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};
PixelRect pixelsOf(const DomainRect& rect, int width, int height, double domainWidth, double domainHeight,
                   double pixelsPerUnit, const std::string& flag);

// Those pixels of the picture (pixelsOf for the checks).
Picture crop(const Picture& picture, const DomainRect& rect, double domainWidth, double domainHeight,
             double pixelsPerUnit, const std::string& flag);

// What the colour bar under a picture says: the numbers at its ends (in the units the label
// names), the field and its unit, where the range came from when it is not a parameter ("p98
// of |curl|"), and the pixel columns [left, right) of the picture it covers (right < 0: all).
struct ColorbarLegend {
  float min = 0, max = 1;
  std::string label;
  std::string range;
  int left = 0, right = -1;
};

// Appends a colour bar under the picture: a gap, the bar itself under the columns it covers
// (`bar` holds the colour of each of them, RGBA: the colormap from min at the left to max at the
// right), tick marks at both ends and the middle with the three values under them, and a line
// naming the field and its unit (and the range's source), dark on white.
void appendColorbar(Picture& picture, const std::vector<std::uint8_t>& bar, const ColorbarLegend& legend);

// The text of the bar (and of the window's panel): ImGui's built-in font (ProggyClean, 13 pixels
// a line), UTF-8, with the Greek letters the labels use (ρ) drawn in its style, since the font
// has none. Pixels of the text at `scale` screen pixels per font pixel: width and height.
int labelWidth(const std::string& text, int scale);
constexpr int kLabelLineHeight = 13;

// The Greek letters for an ImGui font atlas (the window's): addLabelGlyphs before the atlas is
// built, paintLabelGlyphs after (into its 8-bit texture, before the renderer takes it).
void addLabelGlyphs(ImFontAtlas& atlas, ImFont* font, std::vector<int>& rects);
void paintLabelGlyphs(ImFontAtlas& atlas, const std::vector<int>& rects);

// A display range taken from the field (a readback), robust to a few extreme cells: the
// percentiles 1 - fraction and fraction of its finite values ([p2, p98] for 0.98), or, for a
// signed field (`symmetric`), -p .. p with p the `fraction` percentile of their magnitudes.
// Linear interpolation between order statistics. A symmetric p of 0 (a field zero but in a few
// cells) becomes the largest magnitude; a range of no width (a uniform field, all zero) widens
// to its value +- 0.5 (+- 1 around 0), so that the colormap stays defined.
struct ValueRange {
  float min = 0, max = 1;
};
ValueRange percentileRange(const float* values, size_t count, double fraction, bool symmetric);
// "p98": how the bar names a range taken at `fraction`.
std::string percentileName(double fraction);

// The number as the bar's labels print it: %.3g, with no "+" or leading zeros in the exponent.
std::string colorbarLabel(float value);

}  // namespace sf::app
