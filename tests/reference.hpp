#pragma once
// Brute-force oracles for the tests: slow, obviously right, independent of the code under test.
#include <vector>

#include "glyphscan/font/font.hpp"
#include "glyphscan/font/freetype.hpp"
#include "glyphscan/raster/flatten.hpp"
#include "glyphscan/raster/image.hpp"
#include "glyphscan/raster/outline.hpp"

namespace glyphscan::reference {

// Signed area of a closed polygon (shoelace); positive when counter-clockwise in y-down terms... the
// sign only matters relative to the other polygons of the same set.
double signed_area(const std::vector<Vec2>& poly);

// Coverage of pixel (px, py) by the polygons: each polygon clipped to the pixel square (Sutherland-Hodgman
// against the four half-planes), the signed areas summed to the integral of the winding number over the
// square, then the fill rule: non-zero min(|w|, 1), even-odd |w| folded mod 2. This is what accumulation
// computes; it is the exact area only where no two contours overlap inside the pixel.
double pixel_coverage(const Polygons& polys, FillRule rule, int px, int py);

// The largest difference in levels between `image` and pixel_coverage(region, rule, x, y), rounded to the
// nearest level, over its pixels. (Also built into fuzz_outline: no test_support here.)
int worst_level_difference(const GrayImage& image, const Polygons& region, FillRule rule);

// The region the rule calls inside, as non-overlapping polygons (outer contours and holes of opposite
// orientation), by Clipper's boolean union (an independent implementation, exact on a 2^-32 px grid):
// pixel_coverage(filled_region(p, rule), FillRule::NonZero, x, y) is the exact area of p's filled region in
// the pixel, overlaps included.
Polygons filled_region(const Polygons& polys, FillRule rule);

// The distance field's twin (raster/distance.hpp), by other means: the outline flattened to chords of
// 1e-4 px, its filled region's boundary by Clipper's union (filled_region), then every pixel centre against
// every edge of that boundary, its sign by the boundary's winding. Within 1e-4 px (the chords) plus
// Clipper's grid of the exact field.
std::vector<float> signed_distance(const Outline& outline, int width, int height, double spread_px);

// The overlap classification's twin (overlap.hpp), the edge-pair sweep it replaced: flat runs cut to their
// ends, every pair of edges whose boxes meet tested by distance, then the windings. The two answer alike
// unless edges come within kOverlapTouchPx of each other (this one measures the distance, the chains the
// horizontal distance) or a contour turns back along the edge it came by (a spike: Present for the chains).
Overlap classify_overlap(const Polygons& polys);

// convert_outline against its oracle, FreeType's own FT_Outline_Decompose through callbacks on the outline
// translated into the canvas frame (and back): the same contours, starts, segments and fill rule bit for
// bit, a refusal by both, or a difference (which includes one refusing what the other takes).
enum class Agreement { Same, BothRefuse, Differ };
Agreement convert_like_freetype(FT_Outline& ft, const Placement& place);

}  // namespace glyphscan::reference
