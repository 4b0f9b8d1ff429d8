#include "glyphscan/compare.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "glyphscan/error.hpp"

namespace glyphscan {

DiffStats diff_stats(const GrayImage& a, const GrayImage& b) {
  if (a.width() != b.width() || a.height() != b.height())
    throw Error("images differ in size: " + std::to_string(a.width()) + "x" + std::to_string(a.height()) + " and " +
                std::to_string(b.width()) + "x" + std::to_string(b.height()));
  DiffStats s;
  std::int64_t sum_abs = 0, sum_sq = 0, ink_a = 0, ink_b = 0;
  const auto pa = a.pixels(), pb = b.pixels();
  for (std::size_t i = 0; i < pa.size(); ++i) {
    const int va = pa[i], vb = pb[i];
    ink_a += va;
    ink_b += vb;
    if (va == 0 && vb == 0) continue;
    const int d = std::abs(va - vb);
    ++s.inked;
    sum_abs += d;
    sum_sq += d * d;
    s.max_diff = std::max(s.max_diff, d);
    s.within2 += d <= 2;
    s.over2 += d > 2;
    s.over8 += d > 8;
    s.over32 += d > 32;
  }
  s.pixels = static_cast<std::int64_t>(pa.size());
  s.ink_a = ink_a / 255.0;
  s.ink_b = ink_b / 255.0;
  if (s.inked > 0) {
    s.mean_diff = static_cast<double>(sum_abs) / s.inked;
    s.rms = std::sqrt(static_cast<double>(sum_sq) / s.inked);
  }
  s.psnr = s.rms > 0 ? 20 * std::log10(255.0 / s.rms) : std::numeric_limits<double>::infinity();
  return s;
}

}  // namespace glyphscan
