// What a look's tests ask of a picture, on the decoded PNG (support/png.h): that it is not blank
// (its brightness varies), not blown out or crushed over more than a stated share of its pixels,
// and differs from the diagnostic view of the same state. One summary for every chapter's look, so
// that "not saturated" means the same thing in each of them.
#pragma once

#include <cstddef>

#include "support/png.h"

namespace sf::test {

// A rectangle of a picture in pixels from its top-left corner, [x0, x1) x [y0, y1).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};
// The whole picture.
PixelRect wholePicture(const Png& image);

struct PictureSummary {
  double meanLuminance = 0;    // 0..255, Rec. 709 weights
  double luminanceSpread = 0;  // the standard deviation of the luminance, 0..255
  double blownShare = 0;       // share of pixels whose every channel is >= 250 (clipped to white)
  double crushedShare = 0;     // share of pixels whose every channel is <= 5 (black)
  size_t distinctColours = 0;
};
PictureSummary summarise(const Png& image, PixelRect region);
inline PictureSummary summarise(const Png& image) { return summarise(image, wholePicture(image)); }

// A picture with no structure: its luminance varies by less than 2 of 255 (what dithering and
// antialiasing move by), or it has fewer than 4 colours.
bool looksBlank(const PictureSummary& s);

// The mean over the region of |a - b| per channel (0..255); the two must be the same size.
double meanDifference(const Png& a, const Png& b, PixelRect region);
inline double meanDifference(const Png& a, const Png& b) { return meanDifference(a, b, wholePicture(a)); }

}  // namespace sf::test
