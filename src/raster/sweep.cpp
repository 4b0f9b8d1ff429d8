// The exact sweep: the filled region's boundary, whether or not contours overlap.
//
// Overlaps. Accumulation integrates the winding number w over each pixel and applies the rule to the
// integral, so it is the exact area of the filled region only where w takes two values in the pixel that
// the rule tells apart as accumulation does: {c, c + 1} (even-odd), or {0, +-1} or values of one sign
// (non-zero). Two contours of the same direction overlapping inside a pixel ({0, 1, 2}) come out too
// dark, a +1 and a -1 region sharing one ({-1, 0, 1}) too light, as in FreeType and every accumulation
// rasterizer. The filled region is found exactly by sweeping, and the sweep needs no decision first:
//   1. An outline known not to overlap (Overlap::None: w is 0 or one sign's 1 everywhere, which
//      classify_overlap in overlap.hpp can prove) takes the accumulation above alone, untouched.
//      Rendering does not ask: deciding costs more than the sweep it would save, at every size on every
//      font measured (docs/performance.md, "Deciding or sweeping"), so every other fill sweeps.
//   2. The band is swept top to bottom (ExactSweep::fill_band), not by rows but by chains: maximal runs
//      of a contour's edges going one way in y, about 4 to 20 a glyph at any size. The sweep cuts the band
//      into slabs where a chain begins or ends and where two cross. In a slab no two chains cross, so they
//      keep one order by x, and walking them from the left with the winding (0 left of the band, whose
//      left edge holds what is left of it) tells which of them bound the filled region: +1 where it
//      begins, -1 where it ends; the others lie inside it or outside. Only the bounding parts are
//      deposited, with those directions: they enclose the filled region exactly, as a region of winding 0
//      or 1, which accumulation integrates exactly in every cell. A chain keeps its sign from slab to slab
//      as a run, deposited when the sign changes, so that a chain bounding the region from end to end (most
//      of a glyph's) is deposited once, through the same deposit_rows as the fast path; a chain inside the
//      region (the overlaps) is not deposited at all. Crossings are sought only between neighbours in the
//      order (the first crossing below a height is between two chains that are neighbours just above it),
//      by walking their edges together; each chain remembers how far it was found to keep its order with
//      its right neighbour, so that two chains side by side are walked once, not once per slab.
// Tested against Clipper's boolean union (tests/test_raster.cpp: random sets of crossing, coincident,
// nested, sliver and self-intersecting polygons, both rules, partly off the canvas; tests/test_overlap.cpp:
// exact values, every overlapping glyph of Inter at three weights and five sizes), within one level, and
// against accumulation, its twin, on random sets and glyphs where accumulation is exact.
#include "raster/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace glyphscan::raster_detail {


namespace {

inline bool inside(int winding, FillRule rule) { return rule == FillRule::NonZero ? winding != 0 : (winding & 1) != 0; }

// Insertion sort for the few chains of a slab (nearly in order from the slab before); std::sort past
// kSmallSort.
constexpr std::ptrdiff_t kSmallSort = 24;
template <class It, class Less>
void sort_small(It first, It last, Less less) {
  if (last - first > kSmallSort) return std::sort(first, last, less);
  for (It i = first; i != last; ++i)
    for (It j = i; j != first && less(*j, *(j - 1)); --j) std::iter_swap(j, j - 1);
}

}  // namespace

// x of the edge at height y within it: by the share of its height, clamped with NaN going to 0, never by
// a slope (an edge a denormal high has an infinite one, and an infinite per_y: 0 * inf is NaN).
inline double ExactSweep::SweepEdge::x_at(double y) const noexcept {
  const double t = (y - ya) * per_y;
  return xa + (t > 0 ? (t < 1 ? t : 1.0) : 0.0) * (xb - xa);
}

// x of chain c at height y, from its edge `at` on (y is at or below that edge's top).
inline double ExactSweep::chain_x(const Chain& c, double y) const noexcept {
  std::uint32_t i = c.at;
  while (i + 1 < c.end && sweep_edges_[i].yb < y) ++i;
  return sweep_edges_[i].x_at(y);
}

// The band's edges, clipped as the fast path clips them (unless `clip` is false: the edges are inside the
// band), joined into chains: maximal runs of edges one after another in a contour going one way in y,
// each chain's edges top to bottom in sweep_edges_. A horizontal edge ends a chain: its x jumps there.
void ExactSweep::build_chains(const Polygons& polygons, const Accumulator& acc, int x0, int y0, bool clip) {
  sweep_edges_.clear();
  chains_.clear();
  const double dx = x0, dy = y0;
  auto finish = [&] {  // the chain being built: its edges top to bottom, its heights
    if (chains_.empty() || chains_.back().end != kOpenChain) return;
    Chain& c = chains_.back();
    c.end = static_cast<std::uint32_t>(sweep_edges_.size());
    if (c.dir < 0) std::reverse(sweep_edges_.begin() + c.first, sweep_edges_.end());
    c.ya = sweep_edges_[c.first].ya;
    c.yb = sweep_edges_[c.end - 1].yb;
    c.x_lo = c.x_hi = sweep_edges_[c.first].xa;
    for (std::uint32_t k = c.first; k < c.end; ++k) {
      c.x_lo = ordered_min(c.x_lo, sweep_edges_[k].xb);
      c.x_hi = ordered_max(c.x_hi, sweep_edges_[k].xb);
    }
  };
  auto begin = [&](int dir) {
    finish();
    Chain c{};
    c.first = static_cast<std::uint32_t>(sweep_edges_.size());
    c.end = kOpenChain;
    c.dir = dir;
    chains_.push_back(c);
  };
  auto push = [&](double xa, double ya, double xb, double yb) { sweep_edges_.push_back(SweepEdge{xa, ya, xb, yb, 1.0 / (yb - ya)}); };
  // A clipped part of an edge, after the last (in the order the contour runs): it continues the chain
  // when it goes the same way from where the chain's last part ended.
  auto add = [&](double xa, double ya, double xb, double yb, double dir) {
    const int d = static_cast<int>(dir);
    bool joins = false;
    if (!chains_.empty() && chains_.back().end == kOpenChain && chains_.back().dir == d) {
      const SweepEdge& q = sweep_edges_.back();
      joins = d > 0 ? ya == q.yb && xa == q.xb : yb == q.ya && xb == q.xa;
    }
    if (!joins) begin(d);
    push(xa, ya, xb, yb);
  };
  for (std::size_t i = 0; i < polygons.count(); ++i) {
    const std::span<const Vec2> poly = polygons.polygon(i);
    if (poly.size() < 2) continue;
    Vec2 prev{poly.back().x - dx, poly.back().y - dy};
    if (clip) {
      for (Vec2 p : poly) {
        p = {p.x - dx, p.y - dy};
        clip_edge(prev.x, prev.y, p.x, p.y, acc.width(), acc.rows(), add);
        prev = p;
      }
    } else {
      int sense = 0;  // of the chain being built; 0 after a horizontal edge
      for (Vec2 p : poly) {
        p = {p.x - dx, p.y - dy};
        const int d = (p.y > prev.y) - (p.y < prev.y);
        if (d != sense && d != 0) begin(d);
        if (d > 0) push(prev.x, prev.y, p.x, p.y);
        if (d < 0) push(p.x, p.y, prev.x, prev.y);
        sense = d;
        prev = p;
      }
    }
    finish();  // a chain ends with its contour
  }
}

// The first height below `top` and above `until` where chains a and b change their order (one strictly
// right of the other on one side of it, not on the other), or `until` when they keep it from `from` (>= top)
// on: both chains' edges walked from `from`, from their edges i and j (at or above it), the difference of
// their x piecewise linear between the edges' ends. Leaves i and j at the edges holding the height
// returned, and says in `in_order` whether a is not right of b above it.
double ExactSweep::first_crossing(const Chain& a, const Chain& b, double from, double top, double until, std::uint32_t& i, std::uint32_t& j,
                                  bool& in_order) noexcept {
  auto advance = [&](std::uint32_t& k, const Chain& c, double y) {
    while (k + 1 < c.end && sweep_edges_[k].yb <= y) ++k;
  };
  advance(i, a, from);
  advance(j, b, from);
  double y = from, d = sweep_edges_[i].x_at(from) - sweep_edges_[j].x_at(from);
  // Going on from where the two were last found in order, they are in order there, whatever the rounding
  // of x at that height says (it may be a crossing, reached then by other edges).
  if (from > top) d = std::min(d, 0.0);
  bool exact = true;  // whether d is the difference at y, or only its sign (d > 0 or not)
  const std::uint32_t i0 = i, j0 = j;
  auto charged = [&](double height) {  // the budget pays a unit per edge walked
    exact_budget_ -= 1.0 + (i - i0) + (j - j0);
    return height;
  };
  while (y < until) {
    const SweepEdge &u = sweep_edges_[i], &v = sweep_edges_[j];
    const double y_next = ordered_min(ordered_min(u.yb, v.yb), until);
    // Most steps are of edges apart in x, one wholly on the side of the other where it already is: the
    // order holds through the step, with no x computed.
    const bool right = d > 0;
    if (right ? ordered_min(u.xa, u.xb) > ordered_max(v.xa, v.xb) : ordered_max(u.xa, u.xb) <= ordered_min(v.xa, v.xb)) {
      exact = false;
    } else {
      if (!exact) d = right ? std::max(u.x_at(y) - v.x_at(y), std::numeric_limits<double>::min()) : std::min(u.x_at(y) - v.x_at(y), 0.0);
      exact = true;
      const double d_next = u.x_at(y_next) - v.x_at(y_next);
      if (right != (d_next > 0)) {
        const double yc = d == 0 ? y : d_next == 0 ? y_next : std::clamp(y + (y_next - y) * (d / (d - d_next)), y, y_next);
        if (yc > top) {
          in_order = !right;
          return charged(std::min(yc, until));
        }
      }
      d = d_next;
    }
    y = y_next;
    // On to the next edge of a chain whose edge ends here (a chain's edges meet end to end).
    if (u.yb <= y && i + 1 < a.end) ++i;
    if (v.yb <= y && j + 1 < b.end) ++j;
  }
  in_order = !(d > 0);
  return charged(until);
}

// Deposits chain c's run from run_top down to `bottom` (its edges clipped to those heights) with the run's
// sign as direction: +1 where the chain enters the filled region going right, -1 where it leaves it.
template <unsigned Mode>
void ExactSweep::deposit_run(Accumulator& acc, Chain& c, double bottom) noexcept {
  if (c.run_sign != 0 && bottom > c.run_top) {
    const double top = c.run_top, sign = c.run_sign;
    std::uint32_t i = c.run_at;
    while (sweep_edges_[i].yb <= top) ++i;  // the edge holding top
    const SweepEdge& first = sweep_edges_[i];
    const double x_top = top == first.ya ? first.xa : first.x_at(top);
    if (bottom <= first.yb) {  // the run within one edge
      acc.deposit_rows<Mode>(x_top, top, bottom == first.yb ? first.xb : first.x_at(bottom), bottom, sign);
    } else {  // the first edge from top, whole edges, then the one holding bottom cut there
      acc.deposit_rows<Mode>(x_top, top, first.xb, first.yb, sign);
      for (++i; i < c.end && sweep_edges_[i].yb <= bottom; ++i) {
        const SweepEdge& e = sweep_edges_[i];
        acc.deposit_rows<Mode>(e.xa, e.ya, e.xb, e.yb, sign);
      }
      if (i < c.end && sweep_edges_[i].ya < bottom) {
        const SweepEdge& e = sweep_edges_[i];
        acc.deposit_rows<Mode>(e.xa, e.ya, e.x_at(bottom), bottom, sign);
      }
    }
    c.run_at = std::min(i, c.end - 1);  // at or above the edge holding bottom, where the next run begins
  }
  c.run_top = bottom;
}

// The exact path for a band: the sweep by chains of the essay above (step 2), then one resolve.
// Past the budget (hostile outlines) the rest of the band is accumulated as it is, overlaps counted twice.
template <unsigned Mode>
void ExactSweep::fill_band(const Polygons& polygons, FillRule rule, Accumulator& acc, GrayImage& canvas, int x0, int y0, bool clip) {
  build_chains(polygons, acc, x0, y0, clip);
  const std::size_t n = chains_.size();
  by_top_.resize(n);
  for (std::size_t i = 0; i < n; ++i) by_top_[i] = static_cast<std::uint32_t>(i);
  std::sort(by_top_.begin(), by_top_.end(), [&](std::uint32_t a, std::uint32_t b) { return chains_[a].ya < chains_[b].ya; });
  active_.clear();
  auto reach = [&](Chain& c, int run_sign) {  // a chain the sweep reaches, its run from its top
    c.at = c.run_at = c.first;
    c.run_top = c.ya;
    c.run_sign = run_sign;
    c.kept_with = kOpenChain;
  };
  std::size_t next = 0;  // by_top_[next] is the first chain not yet reached
  double y = n > 0 ? chains_[by_top_[0]].ya : 0;
  while (next < n || !active_.empty()) {
    // The chains that end here leave, with their runs deposited; those that begin here join. The slab
    // reaches down to the next end or beginning of a chain, then to the first crossing of neighbours in
    // the order at its mid-height, until no neighbours cross inside it.
    double y_end = std::numeric_limits<double>::infinity();
    std::size_t kept = 0;
    for (const std::uint32_t k : active_) {
      Chain& c = chains_[k];
      if (c.yb <= y) {
        deposit_run<Mode>(acc, c, c.yb);
        continue;
      }
      while (sweep_edges_[c.at].yb <= y) ++c.at;
      y_end = ordered_min(y_end, c.yb);
      active_[kept++] = k;
    }
    active_.resize(kept);
    for (; next < n && chains_[by_top_[next]].ya <= y; ++next) {
      Chain& c = chains_[by_top_[next]];
      reach(c, 0);
      y_end = ordered_min(y_end, c.yb);
      active_.push_back(by_top_[next]);
    }
    if (active_.empty()) {
      if (next < n) y = chains_[by_top_[next]].ya;
      continue;
    }
    if (exact_budget_ < 0) break;
    if (next < n) y_end = ordered_min(y_end, chains_[by_top_[next]].ya);
    bool sort = true;
    while (exact_budget_ >= 0) {
      if (sort) {
        const double y_mid = (y + y_end) * 0.5;
        for (const std::uint32_t k : active_) chains_[k].key = chain_x(chains_[k], y_mid);
        sort_small(active_.begin(), active_.end(), [&](std::uint32_t a, std::uint32_t b) { return chains_[a].key < chains_[b].key; });
        exact_budget_ -= static_cast<double>(active_.size());
      }
      // Each chain remembers the neighbour on its right it was last found to keep its order with, and down to
      // where: the walk goes on from there, so that two chains side by side are walked once, not per slab.
      // Two found the wrong way round all through the slab (equal at mid-height, apart by rounding at the
      // edges' ends) are swapped, and their new neighbours walked in turn.
      double cut = y_end;
      bool swapped = false;
      for (std::size_t i = 0; i + 1 < active_.size(); ++i) {
        Chain& a = chains_[active_[i]];
        const std::uint32_t b = active_[i + 1];
        const bool known = a.kept_with == b && a.kept_until > y;
        if (known && a.kept_until >= cut) continue;
        if (a.x_hi <= chains_[b].x_lo) continue;  // apart all along: b never left of a
        bool in_order = false;
        std::uint32_t i_a = known ? a.kept_edge : a.at, i_b = known ? a.kept_edge_right : chains_[b].at;
        const double crossing = first_crossing(a, chains_[b], known ? a.kept_until : y, y, cut, i_a, i_b, in_order);
        if (crossing < cut) {
          cut = crossing;
        } else if (in_order) {
          a.kept_with = b;
          a.kept_until = cut;
          a.kept_edge = i_a;
          a.kept_edge_right = i_b;
        } else {
          std::swap(active_[i], active_[i + 1]);
          swapped = true;
        }
      }
      if (cut < y_end) {
        y_end = cut;
        sort = true;
      } else if (swapped) {
        sort = false;  // the keys are those of this slab still; sorting them again would undo the swaps
      } else {
        break;
      }
    }
    int w = 0;
    for (const std::uint32_t k : active_) {
      Chain& c = chains_[k];
      const bool was = inside(w, rule);
      w += c.dir;
      const int sign = static_cast<int>(inside(w, rule)) - static_cast<int>(was);
      if (sign != c.run_sign) {
        deposit_run<Mode>(acc, c, y);
        c.run_sign = sign;
      }
    }
    y = y_end;
  }
  if (next < n || !active_.empty()) {  // past the budget: the runs so far, then the rest accumulated
    for (const std::uint32_t k : active_) {
      Chain& c = chains_[k];
      deposit_run<Mode>(acc, c, y);
      c.run_sign = c.dir;
      deposit_run<Mode>(acc, c, c.yb);
    }
    for (; next < n; ++next) {
      Chain& c = chains_[by_top_[next]];
      reach(c, c.dir);
      deposit_run<Mode>(acc, c, c.yb);
    }
  }
  acc.resolve(rule, canvas, x0, y0);
}

template void ExactSweep::fill_band<0>(const Polygons&, FillRule, Accumulator&, GrayImage&, int, int, bool);
template void ExactSweep::fill_band<Accumulator::kSparse>(const Polygons&, FillRule, Accumulator&, GrayImage&, int, int, bool);

}  // namespace glyphscan::raster_detail
