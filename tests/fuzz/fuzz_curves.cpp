// Fuzz target (d): bytes -> curves -> evaluation, split, bounds, intersection, continuity, splines.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "glyphscan/raster/bezier.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/intersect.hpp"
#include "glyphscan/tools/spline.hpp"

using namespace glyphscan;

namespace {

// Finite coordinates only, as the CLI admits them (within 1e9): raw doubles that are not are dropped.
struct Reader {
  const std::uint8_t* p;
  std::size_t n;
  bool next(Vec2& v) {
    while (n >= 16) {
      double x, y;
      std::memcpy(&x, p, 8);
      std::memcpy(&y, p + 8, 8);
      p += 16;
      n -= 16;
      if (std::isfinite(x) && std::isfinite(y) && std::fabs(x) <= 1e9 && std::fabs(y) <= 1e9) {
        v = {x, y};
        return true;
      }
    }
    return false;
  }
};

constexpr std::size_t kMaxDegree = 7;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const std::size_t da = 1 + data[0] % kMaxDegree, db = 1 + data[1] % kMaxDegree;
  Reader r{data + 2, size - 2};
  Bezier a, b;
  Vec2 v;
  while (a.points.size() <= da && r.next(v)) a.points.push_back(v);
  while (b.points.size() <= db && r.next(v)) b.points.push_back(v);
  if (a.points.size() < 2 || b.points.size() < 2) return 0;
  const double t = (data[0] & 0xF0) / 255.0;
  (void)eval(a, t);
  (void)eval_bernstein(a, t);
  (void)split(a, t);
  (void)segment(a, -0.5, 1.5);
  (void)tight_box(a);
  (void)convex_hull(a.points);
  (void)intersect(a, b);
  (void)intersect_line(b.points[0], b.points[1], a);
  if (a.degree() == 3) (void)self_intersections(a);
  (void)join_continuity(a, b);
  std::vector<Vec2> pts = a.points;
  pts.insert(pts.end(), b.points.begin(), b.points.end());
  (void)catmull_rom(pts, (data[1] & 0xF0) / 255.0, data[1] & 1);
  (void)chaikin(pts, data[0] % 5, data[0] & 1);
  return 0;
}
