#pragma once
// Comparing two coverage images of the same grid (ours against FreeType's, or either against an exact
// reference): per-glyph difference statistics in levels of 255.
#include <cstdint>

#include "glyphscan/image.hpp"

namespace glyphscan {

struct DiffStats {
  int max_diff = 0;           // max |a - b| over all pixels
  double mean_diff = 0;       // mean |a - b| over inked pixels (either image non-zero)
  double rms = 0;             // root mean square of a - b over inked pixels
  double psnr = 0;            // 20 log10(255 / rms); infinite when identical
  std::int64_t pixels = 0;    // all pixels compared
  std::int64_t inked = 0;     // pixels where either image has ink
  std::int64_t within2 = 0;   // inked pixels with |a - b| <= 2
  std::int64_t over2 = 0, over8 = 0, over32 = 0;  // pixels with |a - b| > 2, 8, 32
  double ink_a = 0, ink_b = 0;  // total coverage of each, in pixels (sum / 255)
};

// Throws Error when the images differ in size.
DiffStats diff_stats(const GrayImage& a, const GrayImage& b);

}  // namespace glyphscan
