#pragma once
// Overlap classification: Polygons (pixels, y down) -> whether signed-area accumulation alone gives the
// exact area of the filled region (Overlap::None) or the filler's exact sweep is needed where two contours
// meet (Overlap::BetweenContours) or where two chains of edges meet (Overlap::Present: a contour crosses
// or touches itself).
//
// Accumulation integrates the winding number w over each pixel and then applies the fill rule to the
// integral; that equals the area where the rule says "inside" whenever w takes only the values 0 and one
// sign's 1 (see src/raster.cpp). classify_overlap proves that for the whole shape or answers Present:
//   1. no two edges meet, except consecutive edges of one polygon at their shared vertex (edges closer
//      than kOverlapTouchPx count as meeting, so that coincident and touching contours are Present);
//   2. with no crossings the polygons are disjoint simple closed curves, so each region's winding is the
//      sum of the orientations of the polygons around it; the region on either side of every polygon (its
//      first vertex tested against all the others) must have w in {0, s} for one s in {+1, -1}.
// Edges of one polygon that meet make the answer Present; of two polygons, or a failed test 2,
// BetweenContours. Both tests are exact up to kOverlapTouchPx; the answer is Present when the edge-pair
// work passes kMaxOverlapPairs (hostile or enormous outlines), which costs speed, never exactness.
#include <cstddef>

#include "glyphscan/flatten.hpp"
#include "glyphscan/outline.hpp"

namespace glyphscan {

// Edges nearer than this (pixels) count as touching.
inline constexpr double kOverlapTouchPx = 1e-7;
// Edge pairs whose boxes meet that the classification examines before it gives up and answers Present.
inline constexpr std::size_t kMaxOverlapPairs = std::size_t{1} << 22;

// None, BetweenContours or Present (never Unknown). Allocates scratch per call; for glyphs, a few microseconds.
Overlap classify_overlap(const Polygons& polygons);

}  // namespace glyphscan
