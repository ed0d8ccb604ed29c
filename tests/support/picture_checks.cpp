#include "support/picture_checks.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace sf::test {

PixelRect wholePicture(const Png& image) { return {0, 0, image.width, image.height}; }

namespace {
void checkRegion(const Png& image, PixelRect r) {
  if (image.rgba.empty() || r.x0 < 0 || r.y0 < 0 || r.x1 > image.width || r.y1 > image.height || r.x1 <= r.x0 ||
      r.y1 <= r.y0)
    throw std::invalid_argument("picture_checks: the region lies outside the picture, or the picture is empty");
}
}  // namespace

PictureSummary summarise(const Png& image, PixelRect r) {
  checkRegion(image, r);
  PictureSummary s;
  std::set<unsigned> colours;
  double sum = 0, sumSquares = 0;
  size_t blown = 0, crushed = 0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) {
      const unsigned char* p = image.at(x, y);
      const double luminance = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
      sum += luminance;
      sumSquares += luminance * luminance;
      if (std::min({p[0], p[1], p[2]}) >= 250) ++blown;
      if (std::max({p[0], p[1], p[2]}) <= 5) ++crushed;
      colours.insert(unsigned(p[0]) << 16 | unsigned(p[1]) << 8 | p[2]);
    }
  const double n = double(r.x1 - r.x0) * (r.y1 - r.y0);
  s.meanLuminance = sum / n;
  s.luminanceSpread = std::sqrt(std::max(0.0, sumSquares / n - s.meanLuminance * s.meanLuminance));
  s.blownShare = blown / n;
  s.crushedShare = crushed / n;
  s.distinctColours = colours.size();
  return s;
}

bool looksBlank(const PictureSummary& s) { return s.luminanceSpread < 2.0 || s.distinctColours < 4; }

double meanDifference(const Png& a, const Png& b, PixelRect r) {
  checkRegion(a, r);
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument("picture_checks: the two pictures differ in size");
  double sum = 0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x)
      for (int c = 0; c < 3; ++c) sum += std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c]));
  return sum / (3.0 * (r.x1 - r.x0) * (r.y1 - r.y0));
}

}  // namespace sf::test
