#pragma once
// Flattening's steps, shared by flatten() (src/raster/flatten.cpp, over an Outline's segments) and
// flatten_outline() (src/font/font.cpp, over FreeType's points as src/font/outline_walk.hpp finds them), so
// that each walk's steps are inlined into it. Private to the library: not installed.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <span>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/flatten.hpp"

namespace glyphscan::flattening {

inline int clamp_pieces(double n) {
  // n is finite and non-negative for validated outlines; NaN compares false and yields 1.
  if (!(n > 1)) return 1;
  if (n >= kMaxPiecesPerCurve) return kMaxPiecesPerCurve;
  const int whole = static_cast<int>(n);
  return whole + (whole < n);  // ceil, without a libm call on baseline x86-64
}

[[noreturn, gnu::noinline, gnu::cold]] inline void refuse_point_count() {
  throw Error("flattened outline exceeds the limit of " + std::to_string(kMaxPolygonPoints) + " points");
}

// Inline, with the message out of line: it runs once per curve.
inline void reserve_or_throw(const Polygons& out, std::size_t more) {
  if (out.points.size() + more > kMaxPolygonPoints) [[unlikely]]
    refuse_point_count();
}

// Room for n more points, to be written through the pointer: the limit and the capacity are checked once
// per curve, and each vertex is a plain store (the points' allocator leaves new points unwritten).
inline Vec2* extend(Polygons& out, std::size_t n) {
  reserve_or_throw(out, n);
  const std::size_t size = out.points.size();
  out.points.resize(size + n);
  return out.points.data() + size;
}

// FreeType's smooth rasterizer works in integers of 1/256 px ("UPSCALE"d 26.6) with y up; these helpers
// emulate its arithmetic exactly. Our y is down, so y is negated on the way in and out: floors in FreeType's
// frame stay floors (a constant shift of the frame commutes with every average FreeType takes).
constexpr double kFtOnePixel = 256;
constexpr int kFtMaxCubicDepth = 16;  // FreeType's bisection stack holds 16 levels

struct FtPoint {
  std::int64_t x, y;  // 1/256 px, y up
};
inline FtPoint to_ft(Vec2 p) { return {std::llround(p.x * kFtOnePixel), std::llround(-p.y * kFtOnePixel)}; }
inline Vec2 from_ft(FtPoint p) { return {p.x / kFtOnePixel, -p.y / kFtOnePixel}; }

// Conic: 2^k equal pieces, k the smallest with max(|Ax|, |Ay|) / 4^k <= ONE_PIXEL / 4; FreeType's
// forward differencing yields the exact curve points rounded down.
inline void flatten_quad_like_freetype(const Segment& s, Polygons& out) {
  const FtPoint p0 = to_ft(s.p[0]), p1 = to_ft(s.p[1]), p2 = to_ft(s.p[2]);
  const std::int64_t ax = p0.x - 2 * p1.x + p2.x, ay = p0.y - 2 * p1.y + p2.y;
  std::int64_t d = std::max(std::abs(ax), std::abs(ay));
  int n = 1;
  while (d > kFtOnePixel / 4 && n < kMaxPiecesPerCurve) {
    d >>= 2;
    n *= 2;
  }
  Vec2* vertex = extend(out, n);
  const double bx = 2.0 * (p1.x - p0.x), by = 2.0 * (p1.y - p0.y);
  for (int i = 1; i < n; ++i) {
    const double t = static_cast<double>(i) / n;
    *vertex++ = from_ft({p0.x + static_cast<std::int64_t>(std::floor(t * (bx + t * ax))),
                         p0.y + static_cast<std::int64_t>(std::floor(t * (by + t * ay)))});
  }
  *vertex = s.p[2];
}

// Cubic: bisect (FreeType's integer split, one rounding per point) until the control points are within
// half a pixel of the chord's trisection points.
inline void flatten_cubic_like_freetype(const Segment& s, Polygons& out) {
  FtPoint stack[kFtMaxCubicDepth * 3 + 4];  // arcs stored end first, as in FreeType: [end, c2, c1, start]
  FtPoint* arc = stack;
  arc[0] = to_ft(s.p[3]);
  arc[1] = to_ft(s.p[2]);
  arc[2] = to_ft(s.p[1]);
  arc[3] = to_ft(s.p[0]);
  const std::int64_t limit = static_cast<std::int64_t>(kFtOnePixel / 2);
  auto split = [](FtPoint* base) {
    auto one = [](std::int64_t* v) {  // v[k] is the coordinate of base[k]
      std::int64_t a = v[0] + v[1], b = v[1] + v[2], c = v[2] + v[3];
      v[6] = v[3];
      v[5] = c >> 1;
      c += b;
      v[4] = c >> 2;
      v[1] = a >> 1;
      a += b;
      v[2] = a >> 2;
      v[3] = (a + c) >> 3;
    };
    std::int64_t xs[7], ys[7];
    for (int k = 0; k < 4; ++k) {
      xs[k] = base[k].x;
      ys[k] = base[k].y;
    }
    one(xs);
    one(ys);
    for (int k = 0; k < 7; ++k) base[k] = {xs[k], ys[k]};
  };
  for (;;) {
    const bool flat = std::abs(2 * arc[0].x - 3 * arc[1].x + arc[3].x) <= limit &&
                      std::abs(2 * arc[0].y - 3 * arc[1].y + arc[3].y) <= limit &&
                      std::abs(arc[0].x - 3 * arc[2].x + 2 * arc[3].x) <= limit &&
                      std::abs(arc[0].y - 3 * arc[2].y + 2 * arc[3].y) <= limit;
    if (flat || arc == stack + 3 * kFtMaxCubicDepth) {
      reserve_or_throw(out, 1);
      out.points.push_back(from_ft(arc[0]));
      if (arc == stack) return;
      arc -= 3;
      continue;
    }
    split(arc);
    arc += 3;
  }
}

// x^(1/3) for x >= 0 (0 for NaN), at most 2e-6 above the true root and never below it (checked on 10^7
// random x over 10^-260 .. 10^260; Newton's steps for a cube root approach from above): the exponent
// divided by three from the bits, then two Newton steps. A fifth of libm's cbrt, which was a tenth of
// the time spent on a small glyph.
inline double cube_root(double x) {
  if (!(x > 0)) return 0;
  if (!(x < 1e300)) return x;  // infinity, or so large that any count is capped anyway
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits = bits / 3 + 0x2A9F7893782DA1CEull;  // a third of the exponent, re-biased
  double y;
  std::memcpy(&y, &bits, sizeof y);
  y = (2 * y + x / (y * y)) * (1.0 / 3);
  y = (2 * y + x / (y * y)) * (1.0 / 3);
  return y * (1 + 1e-6);
}

// The parameters of n balanced pieces: the inner pieces' length h = 1 / (n - 2 + sqrt(2)), the end
// pieces' h / sqrt(2) and h^2, tabulated for the small counts of most curves with the inverse h^-2 that
// the count compares: divisions and roots are long-latency steps on a curve's critical path, which at
// small sizes is most of a glyph's (GCC keeps a division by a constant such as 12 or sqrt(2) a division).
constexpr int kTabulatedPieces = 12;
struct PieceLengths {
  double inner = 0, end = 0, inner_squared = 0;
};
constexpr PieceLengths piece_lengths(int n) {
  const double h = 1 / (n - 2 + std::numbers::sqrt2);
  return {h, h / std::numbers::sqrt2, h * h};
}
struct PieceTable {
  PieceLengths lengths[kTabulatedPieces + 1] = {};
  double inverse_squared[kTabulatedPieces + 1] = {};  // 1 / h^2
  constexpr PieceTable() {
    for (int n = 2; n <= kTabulatedPieces; ++n) {
      lengths[n] = piece_lengths(n);
      const double m = n - 2 + std::numbers::sqrt2;
      inverse_squared[n] = m * m;
    }
  }
};
constexpr PieceTable kPieces;

// By reference into the table for small counts (a returned copy went through the stack), else computed
// into `spare`.
inline const PieceLengths& lengths_of(int n, PieceLengths& spare) {
  if (n <= kTabulatedPieces) return kPieces.lengths[n];
  spare = piece_lengths(n);
  return spare;
}

// The exact rule's factors at one tolerance (below), squared as the count compares them: its divisions and
// products, done once per outline rather than once per curve, and not at all at the default tolerance.
struct Factors {
  double quad_distance2, cubic_distance2, area2;
};
constexpr double squared(double v) { return v * v; }
constexpr Factors factors_for(double tol) {
  return {squared(1 / (12 * tol)), squared(std::numbers::sqrt2 / (12 * tol)), squared(1 / (8 * tol * kAreaScalePx))};
}
constexpr Factors kDefaultFactors = factors_for(kDefaultTolerancePx);

// What the exact rule takes from a cubic: second2 = 36 max(|D1|^2, |D2|^2) >= |B''|^2, for the second
// differences D1 = E1 - E0 and D2 = E2 - E1 of its control polygon's edges E0, E1, E2, and bend2 = the
// square of 18 max(|X01|, |X12|, |X02 - X12|, |X02 - X01|) >= |B' x B''|^2, for Xij = Ei x Ej.
// bounds_of_cubic uses SSE2 where the target has it; scalar_bounds_of_cubic is its reference, with the
// same operations in the same order, so the two agree to the bit.
struct CubicBounds {
  double second2 = 0, bend2 = 0;
};

// The cubic's bounds for the rule below, in scalar arithmetic: the reference.
inline CubicBounds scalar_bounds_of_cubic(const Vec2& p0, const Vec2& p1, const Vec2& p2, const Vec2& p3) {
  const Vec2 e0 = p1 - p0, e1 = p2 - p1, e2 = p3 - p2, d1 = e1 - e0, d2 = e2 - e1;
  const double x01 = cross(e0, e1), x12 = cross(e1, e2), x02 = cross(e0, e2);
  const double bend = 18 * std::max(std::max(std::abs(x01), std::abs(x12)), std::max(std::abs(x02 - x12), std::abs(x02 - x01)));
  return {36 * std::max(dot(d1, d1), dot(d2, d2)), bend * bend};
}

#if defined(__SSE2__)
// The same operations two lanes at a time: (x01, x12) by one product of the edges' pairs, the bend's four
// terms by two maxima. GCC computed the scalar version lane by lane, with a register copy for most
// steps: a cubic's count took about 95 instructions and now takes about 60, and a small glyph is mostly
// curves.
inline CubicBounds bounds_of_cubic(const Vec2& p0, const Vec2& p1, const Vec2& p2, const Vec2& p3) {
  const __m128d q0 = _mm_loadu_pd(&p0.x), q1 = _mm_loadu_pd(&p1.x), q2 = _mm_loadu_pd(&p2.x), q3 = _mm_loadu_pd(&p3.x);
  const __m128d e0 = _mm_sub_pd(q1, q0), e1 = _mm_sub_pd(q2, q1), e2 = _mm_sub_pd(q3, q2);
  // (x01, x12) = (e0.x, e1.x) (e1.y, e2.y) - (e0.y, e1.y) (e1.x, e2.x)
  const __m128d x = _mm_sub_pd(_mm_mul_pd(_mm_unpacklo_pd(e0, e1), _mm_unpackhi_pd(e1, e2)),
                               _mm_mul_pd(_mm_unpackhi_pd(e0, e1), _mm_unpacklo_pd(e1, e2)));
  const __m128d m = _mm_mul_pd(e0, _mm_shuffle_pd(e2, e2, 1));             // (e0.x e2.y, e0.y e2.x)
  const __m128d x02 = _mm_sub_pd(_mm_unpacklo_pd(m, m), _mm_unpackhi_pd(m, m));  // x02 in both lanes
  const __m128d w = _mm_sub_pd(x02, _mm_shuffle_pd(x, x, 1));              // (x02 - x12, x02 - x01)
  const __m128d magnitude = _mm_castsi128_pd(_mm_set1_epi64x(0x7fffffffffffffff));
  const __m128d most = _mm_max_pd(_mm_and_pd(x, magnitude), _mm_and_pd(w, magnitude));
  const double bend = 18 * _mm_cvtsd_f64(_mm_max_sd(most, _mm_unpackhi_pd(most, most)));
  const __m128d d1 = _mm_sub_pd(e1, e0), d2 = _mm_sub_pd(e2, e1);
  const __m128d s1 = _mm_mul_pd(d1, d1), s2 = _mm_mul_pd(d2, d2);
  const __m128d lengths = _mm_add_pd(_mm_unpacklo_pd(s1, s2), _mm_unpackhi_pd(s1, s2));  // (|d1|^2, |d2|^2)
  return {36 * _mm_cvtsd_f64(_mm_max_sd(lengths, _mm_unpackhi_pd(lengths, lengths))), bend * bend};
}
#else
inline CubicBounds bounds_of_cubic(const Vec2& p0, const Vec2& p1, const Vec2& p2, const Vec2& p3) {
  return scalar_bounds_of_cubic(p0, p1, p2, p3);
}
#endif

// The exact rule at one tolerance.
//
// The distance factors: with h the inner piece's parameter length and u in [0, 1] along a piece, the
// deviation is h^2 (b_m (1/12 - u (1 - u) / 2) + h c g(u)) for b_m = B'' at the piece's middle,
// c = B''' (zero for a quadratic) and |g| <= 1/24; since b_m -+ h c / 2 are B'' at the piece's ends,
// |b_m| / 12 + h |c| / 24 = (|b_m| + |h c / 2|) / 12 <= sqrt(2) max|B''| / 12.
class BalancedRule {
 public:
  // At the default tolerance the factors are constants: three divisions fewer at the start of every
  // glyph, where they delay the first curve's count.
  explicit BalancedRule(double tol) : f_(tol == kDefaultTolerancePx ? kDefaultFactors : factors_for(tol)) {}

  // Quadratic: B'' = 2 (P0 - 2 P1 + P2), and the bend B' x B'' = 4 (P1 - P0) x (P2 - P1) is constant.
  int pieces(Vec2 p0, Vec2 p1, Vec2 p2) const {
    const Vec2 d = p0 - 2.0 * p1 + p2, e0 = p1 - p0, e1 = p2 - p1;
    const double bend = 4 * cross(e0, e1);
    return count(4 * dot(d, d), bend * bend, f_.quad_distance2);
  }
  // Cubic: B'' = 6 ((1 - t) D1 + t D2), largest at an end. With B' = 3 sum b2_k(u) E_k and
  // B'' = 6 sum b1_j(v) D_j, B'(u) x B''(v) = 18 sum b2_k(u) b1_j(v) E_k x D_j, and the six E_k x D_j
  // are X01 (twice), X12 (twice), X02 - X12 and X02 - X01: their largest magnitude bounds the bend
  // anywhere in a piece, even between two of its parameters.
  int pieces(const Vec2& p0, const Vec2& p1, const Vec2& p2, const Vec2& p3) const {
    const CubicBounds b = bounds_of_cubic(p0, p1, p2, p3);
    return count(b.second2, b.bend2, f_.cubic_distance2);
  }

 private:
  // Pieces for a curve with |B''|^2 <= second2 and |B' x B''|^2 <= bend2: the smallest n whose inner
  // pieces, of parameter length h = 1 / (n - 2 + sqrt(2)), meet both rules, distance c |B''| h^2 <= 1 and
  // area |B' x B''| h^3 / (8 tol kAreaScalePx) <= 1, compared squared so that small counts need no root.
  // A curve is never one chord: a chord always loses area to the same side, and the many tiny curves of
  // a small glyph can put several such losses in one pixel; two balanced pieces lose none.
  int count(double second2, double bend2, double distance2) const {
    if (second2 == 0) return 1;
    const double by_distance4 = distance2 * second2, by_area6 = bend2 * f_.area2;
    for (int n = 2; n <= kTabulatedPieces; ++n) {
      const double m2 = kPieces.inverse_squared[n];
      if (m2 * m2 >= by_distance4 && m2 * m2 * m2 >= by_area6) return n;
    }
    const double by_distance = std::sqrt(std::sqrt(by_distance4)), by_area = cube_root(std::sqrt(by_area6));
    return std::max(kTabulatedPieces + 1, clamp_pieces(std::max(by_distance, by_area) + 2 - std::numbers::sqrt2));
  }

  Factors f_;
};

// The area-balanced polygon of a quadratic P(t) = P0 + t (B + t A), A = P0 - 2 P1 + P2, B = 2 (P1 - P0),
// in n pieces: vertex i is P(t_i) - (h^2 / 12) P''(t_i) = P(t_i) - (h^2 / 6) A at t_i = e + (i - 1) h, a
// quadratic in i with constant second difference 2 A h^2, so two additions per vertex (forward
// differences, whose rounding grows only linearly in n). Forced inline into the walk (PolygonBuilder),
// where the cubic's is not: docs/performance.md, "Choices measured".
[[gnu::always_inline]] inline void emit_balanced(Vec2 p0, Vec2 p1, Vec2 p2, int n, Polygons& out) {
  Vec2* vertex = extend(out, n);
  if (n > 1) {
    const Vec2 a = p0 - 2.0 * p1 + p2, b = 2.0 * (p1 - p0);
    PieceLengths spare;
    const PieceLengths& l = lengths_of(n, spare);
    const double h = l.inner, e = l.end;
    Vec2 v = p0 + e * (b + e * a) - (l.inner_squared * (1.0 / 6)) * a;
    Vec2 step = h * b + ((2 * e + h) * h) * a;
    const Vec2 step_change = (2 * l.inner_squared) * a;
    for (int i = 1; i < n; ++i) {
      *vertex++ = v;
      v += step;
      step += step_change;
    }
  }
  *vertex = p2;
}

// The area-balanced polygon of a cubic P(t) = P0 + t (C + t (B + t A)) in n pieces: vertex i is
// V(t_i) = P(t_i) - s P''(t_i), s = h^2 / 12, P'' = 2 B + 6 A t, itself a cubic in t,
// (P0 - 2 s B) + t ((C - 6 s A) + t (B + t A)), evaluated directly at each t_i (forward differences of a
// cubic lose too much to rounding at the largest counts).
inline void emit_balanced(Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3, int n, Polygons& out) {
  Vec2* vertex = extend(out, n);
  if (n > 1) {
    const Vec2 a = p3 - p0 + 3.0 * (p1 - p2), b = 3.0 * (p0 - 2.0 * p1 + p2), c = 3.0 * (p1 - p0);
    PieceLengths spare;
    const PieceLengths& l = lengths_of(n, spare);
    const double h = l.inner, shift = l.inner_squared * (1.0 / 12);
    const Vec2 k0 = p0 - (2 * shift) * b, k1 = c - (6 * shift) * a;
    double t = l.end;
    for (int i = 1; i < n; ++i, t += h) *vertex++ = k0 + t * (k1 + t * (b + t * a));
  }
  *vertex = p3;
}

// Chords: n pieces with vertices on the curve at t = i / n, from the power basis p0 + t (c1 + t (c2 + t c3)).
inline void emit_chords(Vec2 p0, Vec2 c1, Vec2 c2, Vec2 c3, Vec2 end, int n, Polygons& out) {
  Vec2* vertex = extend(out, n);
  for (int i = 1; i < n; ++i) {
    const double t = static_cast<double>(i) / n;
    *vertex++ = p0 + t * (c1 + t * (c2 + t * c3));
  }
  *vertex = end;
}

inline void check_tolerance(double tol) {
  if (!(tol >= kMinTolerancePx && tol <= kMaxTolerancePx))
    throw Error("flattening tolerance " + exact_number(tol) + " px is out of range (valid: " + exact_number(kMinTolerancePx) + " to " +
                exact_number(kMaxTolerancePx) + ")");
}


// Segments to polygons as a builder hands them over, in Outline's builder interface: flatten() drives it
// over an Outline's segments, flatten_outline() over FreeType's points as outline_walk finds them, so
// that a glyph on the hot path is never stored as segments. Each contour starts with its first point and
// ends with its last segment's end (its start again: the closing edge has length zero, which adds
// nothing); a contour of fewer than three points encloses nothing and is dropped. The mode is a template
// parameter, so that the walk's inlined steps test it nowhere. Lines and quadratics are forced inline into
// the walk, cubics are not (forced, the walk runs short of registers): docs/performance.md, "Choices
// measured".
template <FlattenMode mode_>
class PolygonBuilder {
 public:
  PolygonBuilder(const Flattening& how, Polygons& out)
      : tol_(how.tolerance_px), rule_(mode_ == FlattenMode::Exact ? how.tolerance_px : kDefaultTolerancePx), out_(out) {
    if constexpr (mode_ != FlattenMode::FreeType) check_tolerance(tol_);
    out.clear();
  }
  [[gnu::always_inline]] void move_to(Vec2 p) {
    end_contour();
    first_ = out_.points.size();
    open_ = true;
    line_to(p);
  }
  [[gnu::always_inline]] void line_to(Vec2 p) {
    reserve_or_throw(out_, 1);
    out_.points.push_back(p);
    current_ = p;
  }
  [[gnu::always_inline]] void quad_to(Vec2 c, Vec2 p) {
    const Vec2 p0 = current_;
    current_ = p;
    if constexpr (mode_ == FlattenMode::Exact)
      emit_balanced(p0, c, p, rule_.pieces(p0, c, p), out_);
    else if constexpr (mode_ == FlattenMode::FreeType)
      flatten_quad_like_freetype(Segment{SegmentKind::Quad, {p0, c, p, {}}}, out_);
    else  // power basis P0 + t (2 (P1 - P0) + t (P0 - 2 P1 + P2))
      emit_chords(p0, 2.0 * (c - p0), p0 - 2.0 * c + p, Vec2{}, p, pieces_for(QuadBezier{p0, c, p}, tol_), out_);
  }
  void cubic_to(Vec2 c1, Vec2 c2, Vec2 p) {
    const Vec2 p0 = current_;
    current_ = p;
    if constexpr (mode_ == FlattenMode::Exact)
      emit_balanced(p0, c1, c2, p, rule_.pieces(p0, c1, c2, p), out_);
    else if constexpr (mode_ == FlattenMode::FreeType)
      flatten_cubic_like_freetype(Segment{SegmentKind::Cubic, {p0, c1, c2, p}}, out_);
    else  // power basis P0 + t (3 (P1 - P0) + t (3 (P0 - 2 P1 + P2) + t (P3 - P0 + 3 (P1 - P2))))
      emit_chords(p0, 3.0 * (c1 - p0), 3.0 * (p0 - 2.0 * c1 + c2), p - p0 + 3.0 * (c1 - c2), p, pieces_for(CubicBezier{p0, c1, c2, p}, tol_),
                  out_);
  }
  void finish() { end_contour(); }

 private:
  void end_contour() {
    if (!open_) return;
    open_ = false;
    if (out_.points.size() - first_ < 3)  // a point or a back-and-forth line encloses nothing
      out_.points.resize(first_);
    else
      out_.ends.push_back(static_cast<std::uint32_t>(out_.points.size()));
  }

  double tol_;
  BalancedRule rule_;
  Polygons& out_;
  Vec2 current_{};
  std::size_t first_ = 0;
  bool open_ = false;
};

// The segments `walk` hands a builder (walk(builder) calls its move_to, line_to, quad_to and cubic_to)
// flattened by the builder of how.mode into `out`.
template <class Walk>
void flatten_by_mode(const Flattening& how, Polygons& out, const Walk& walk) {
  const auto run = [&]<FlattenMode mode>() {
    PolygonBuilder<mode> builder(how, out);
    walk(builder);
    builder.finish();
  };
  switch (how.mode) {
    case FlattenMode::Exact: return run.template operator()<FlattenMode::Exact>();
    case FlattenMode::Chords: return run.template operator()<FlattenMode::Chords>();
    case FlattenMode::FreeType: return run.template operator()<FlattenMode::FreeType>();
  }
}

}  // namespace glyphscan::flattening
