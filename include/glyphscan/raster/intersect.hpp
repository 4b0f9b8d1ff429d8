#pragma once
// Intersection by subdivision (the lecture's use of the convex-hull property): two curves cannot meet where
// their control boxes are disjoint, so both are split in halves, disjoint pairs are dropped, and the
// survivors are refined until their parameter intervals are below a tolerance. Work is bounded: at most
// kMaxIntersectionPairs live pairs per level and kMaxIntersectionWork pairs examined per call (one budget
// shared by all the piece pairs of a self-intersection), so tangent or overlapping curves (which never
// separate) end with a bounded set of representative points instead of running away.
#include <vector>

#include "glyphscan/raster/bezier.hpp"

namespace glyphscan {

inline constexpr int kMaxIntersectionPairs = 512;
inline constexpr int kMaxIntersectionDepth = 48;
inline constexpr long kMaxIntersectionWork = long{kMaxIntersectionPairs} * kMaxIntersectionDepth;
// Hits closer than this in both parameters are one intersection (tangencies otherwise yield clusters).
inline constexpr double kIntersectionMergeParam = 1e-5;

struct Intersection {
  double t = 0, u = 0;  // parameters on the first and second curve
  Vec2 point;           // the midpoint of the two curve points
};

// Points where curve a meets curve b, sorted by t, duplicates within `tolerance` in t or u merged.
// Two lines are solved in closed form (parallel ones on one line give the two ends of their overlap);
// everything else is subdivided.
std::vector<Intersection> intersect(const Bezier& a, const Bezier& b, double tolerance = 1e-9);
// The same with the subdivision's work drawn from `budget` (pairs examined), which many calls share: lint
// gives each glyph one, so that a glyph of many coincident curves ends in bounded time. Once it is spent,
// only the closed forms answer (subdivided pairs give no points).
std::vector<Intersection> intersect(const Bezier& a, const Bezier& b, double tolerance, long& budget);
// The subdivision alone: the reference twin of intersect's closed form.
std::vector<Intersection> intersect_by_subdivision(const Bezier& a, const Bezier& b, double tolerance = 1e-9);
// Where the curve crosses itself: pairs t < u with P(t) = P(u) (a cubic has at most one).
std::vector<Intersection> self_intersections(const Bezier& c, double tolerance = 1e-9);
// Where the infinite line through p0 and p1 meets the curve (u is the parameter along p0 -> p1).
std::vector<Intersection> intersect_line(Vec2 p0, Vec2 p1, const Bezier& c, double tolerance = 1e-12);

}  // namespace glyphscan
