#pragma once
// Overlap classification: Polygons (pixels, y down) -> whether signed-area accumulation alone gives the
// exact area of the filled region (Overlap::None) or the filler's exact sweep is needed where two contours
// meet (Overlap::BetweenContours) or where two chains of edges meet (Overlap::Present: a contour crosses
// or touches itself).
//
// Accumulation integrates the winding number w over each pixel and then applies the fill rule to the
// integral; that equals the area where the rule says "inside" whenever w takes only the values 0 and one
// sign's 1 (see src/raster/sweep.cpp). classify_overlap proves that for the whole shape or answers Present:
//   1. no two edges meet, except consecutive edges of one polygon at their shared vertex. Edges "meet"
//      when some horizontal line finds them within kOverlapTouchPx of each other (a horizontal distance:
//      never more than the true one, so an answer of "apart" is robust to rounding), so coincident and
//      touching contours are not None. Edges that are all horizontal bound nothing and are left out.
//   2. with no crossings the polygons are disjoint simple closed curves, so each region's winding is the
//      sum of the orientations of the polygons around it; the region on either side of every polygon (its
//      first vertex tested against all the others) must have w in {0, s} for one s in {+1, -1}.
// Edges of one polygon that meet make the answer Present; of two polygons, or a failed test 2,
// BetweenContours. The answer is Present when the work passes kMaxOverlapPairs (hostile or enormous
// outlines), which costs speed, never exactness.
//
// How test 1 is fast. Each polygon is cut into chains, maximal runs of edges that turn back neither in y
// nor in x (flat edges join the run before them in y, vertical ones in x); a chain is a function of y,
// so it cannot cross itself, and two chains can meet only where their boxes do. Chains sorted by their
// left side are swept in x; two whose boxes meet, and whose x ranges over their common height still meet
// (each is monotone in x, so its range there lies between its positions at the top and at the bottom), are
// merged in y: between consecutive vertices of either, both are straight, so they cross or touch there only
// if their order in x changes or closes up at a vertex's height. Consecutive chains of one contour share a
// vertex; where that is all they can share (a turn in x, or the top of an arch with one chain on each side)
// no merge is needed. A glyph of 59 vertices at 8 px has about 12 chains, 22 pairs whose boxes meet, 5
// merges and 29 vertex tests (the edge-pair sweep it replaces, kept in tests/reference.cpp as the twin,
// examined about 50 pairs of edges with a distance test each).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "glyphscan/raster/flatten.hpp"
#include "glyphscan/raster/outline.hpp"
#include "glyphscan/raster/uninitialized.hpp"

namespace glyphscan {

// Edges nearer than this (pixels, along a horizontal line) count as touching.
inline constexpr double kOverlapTouchPx = 1e-7;
// Steps (chain pairs examined, vertices merged, winding tests) the classification takes before it gives
// up and answers Present.
inline constexpr std::size_t kMaxOverlapPairs = std::size_t{1} << 22;

// The classification with its scratch kept between calls: it allocates only when an outline has more
// points or chains than any before. Not thread-safe; use one per thread.
class OverlapClassifier {
 public:
  // None, BetweenContours or Present (never Unknown).
  Overlap classify(const Polygons& polygons);

  // What a pair of chains comes to (the implementation's; not part of the answer).
  enum class Meeting { Apart, Meet, TooMuchWork };

 private:
  struct Chain {
    std::uint32_t begin, end;  // its vertices in points_, y non-decreasing
    std::uint32_t polygon;     // index into polygons_
    std::uint32_t rank;        // position among its polygon's chains: consecutive ranks share a vertex
    int dir;                   // +1 walked downward (y growing), -1 upward
    double x0, x1, y0, y1;     // its box
    Vec2 start;                // the vertex it shares with the chain before it (where it was cut)
  };
  struct PolygonChains {
    std::uint32_t count;  // its chains
    double area;          // shoelace, > 0 clockwise on screen (winding -1 inside)
    Vec2 probe;           // a vertex, for test 2
  };
  void add_polygon(std::span<const Vec2> polygon);
  Meeting meet(const Chain& a, const Chain& b);
  int winding_at(Vec2 q, std::uint32_t skip_polygon) const;

  std::vector<Vec2, UninitializedAllocator<Vec2>> ring_;  // one polygon's vertices, repeated points dropped, twice
  std::vector<Vec2, UninitializedAllocator<Vec2>> points_;
  std::vector<Chain> chains_;
  std::vector<PolygonChains> polygons_;
  std::size_t work_ = 0;
};

// One classification with scratch of its own. Allocates per call; for glyphs, about a microsecond.
Overlap classify_overlap(const Polygons& polygons);

}  // namespace glyphscan
