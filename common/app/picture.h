// What --png can add to the picture of the field: a crop to a part of the domain (to zoom on a
// small feature), and a colour bar under it that says which value each colour stands for. CPU
// work on RGBA pixels, rows bottom-up as OpenGL reads them and app::writePng takes them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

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

// Appends a colour bar under the picture, as wide as it: a gap, the bar itself (`bar` holds the
// colour of each of its columns, RGBA, `picture.width` of them: the colormap from min at the
// left to max at the right), tick marks at both ends and the middle, and the three values
// under them in a small built-in pixel font, dark on white.
void appendColorbar(Picture& picture, const std::vector<std::uint8_t>& bar, float min, float max);

// The number as the bar's labels print it: %.3g, with no "+" or leading zeros in the exponent.
std::string colorbarLabel(float value);

}  // namespace sf::app
