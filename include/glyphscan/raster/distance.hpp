#pragma once
// Signed distance fields: at each pixel centre, the distance to the boundary of an outline's filled region,
// positive inside. The boundary is the filled region's own: where contours overlap, the edges that lie
// inside the region do not count (FreeType's sdf renderer measures to every edge, and is wrong there). The
// 8-bit form is FreeType's (FT_RENDER_MODE_SDF): 128 at the edge, 128 + 128 d / spread truncated toward
// zero, clamped to [0, 255], so that the images are interchangeable.
//
// How. Lines and quadratics are measured in closed form (the nearest point of a quadratic is a root of a
// cubic, solved by Cardano's formula); a cubic is first replaced by quadratics within
// kDistanceCubicTolerancePx of it (the bound sqrt(3)/36 |P3 - 3 P2 + 3 P1 - P0| of the midpoint
// quadratic, halved until it holds), so the field is within that of the exact one. The region's boundary
// is found once per outline: every curve is cut where another crosses it (raster/intersect.hpp), and a
// piece belongs to the boundary when the fill rule tells its two sides apart (the winding just off its
// middle, either side).
#include <cstdint>
#include <vector>

#include "glyphscan/raster/image.hpp"
#include "glyphscan/raster/outline.hpp"

namespace glyphscan {

inline constexpr double kDistanceCubicTolerancePx = 1e-5;
// The spreads FreeType's sdf renderer takes, in pixels; ours take the same.
inline constexpr double kMinSpreadPx = 2;
inline constexpr double kMaxSpreadPx = 32;
inline constexpr double kDefaultSpreadPx = 8;

struct DistanceField {
  int width = 0, height = 0;
  double spread_px = 0;
  std::vector<float> distances;  // row by row from the top: pixels, positive inside, within [-spread, spread]
  float at(int x, int y) const { return distances[static_cast<std::size_t>(y) * width + x]; }
};

// Throws Error naming the spread when it is outside [kMinSpreadPx, kMaxSpreadPx].
void check_spread(double spread_px);

// The field of `outline` (pixels, y down, as Renderer takes it; contours close themselves) on a width x
// height canvas whose pixel (x, y) has its centre at (x + 0.5, y + 0.5), each distance clamped to the
// spread. Throws Error for a spread outside [kMinSpreadPx, kMaxSpreadPx], a canvas past the limits, or an
// outline Outline::validate refuses.
DistanceField signed_distance(const Outline& outline, int width, int height, double spread_px);

// FreeType's byte for a distance (see above).
std::uint8_t sdf_byte(double distance_px, double spread_px);
// The field in FreeType's bytes.
GrayImage sdf_bytes(const DistanceField& field);
// The distance a byte stands for: the middle of the distances that give it. A step is spread / 128; the
// middle is within half a step of every distance of its byte, and within a whole one for 128 (which takes
// both signs).
double sdf_distance(std::uint8_t byte, double spread_px);

}  // namespace glyphscan
