#include "font/colr.hpp"

#include FT_COLOR_H
#include FT_TRUETYPE_TABLES_H
#include FT_TRUETYPE_TAGS_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "glyphscan/font/freetype.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/raster.hpp"

namespace glyphscan {

namespace {

// Reads of the COLR table through FT_Load_Sfnt_Table at an offset: no copy of the whole table, and a read
// past its end gives zeros and marks the reader bad (the paint it belongs to is then skipped).
class Table {
 public:
  explicit Table(FT_Face face) : face_(face) {
    FT_ULong length = 0;
    if (FT_Load_Sfnt_Table(face, TTAG_COLR, 0, nullptr, &length) == 0) size_ = length;
  }
  std::uint64_t size() const { return size_; }
  bool ok() const { return ok_; }
  std::uint32_t u(std::uint64_t at, int bytes) {
    std::uint8_t b[4] = {};
    FT_ULong length = static_cast<FT_ULong>(bytes);
    if (at + static_cast<std::uint64_t>(bytes) > size_ || FT_Load_Sfnt_Table(face_, TTAG_COLR, static_cast<FT_Long>(at), b, &length) != 0) {
      ok_ = false;
      return 0;
    }
    std::uint32_t v = 0;
    for (int i = 0; i < bytes; ++i) v = v << 8 | b[i];
    return v;
  }
  double fword(std::uint64_t at) { return static_cast<std::int16_t>(u(at, 2)); }
  double f2dot14(std::uint64_t at) { return static_cast<std::int16_t>(u(at, 2)) / 16384.0; }
  double fixed(std::uint64_t at) { return static_cast<std::int32_t>(u(at, 4)) / 65536.0; }

 private:
  FT_Face face_;
  std::uint64_t size_ = 0;
  bool ok_ = true;
};

// The paint table of a glyph in the BaseGlyphList (binary search by glyph id), 0 when none.
std::uint64_t base_paint(Table& t, unsigned glyph, std::uint64_t& layer_list) {
  if (t.size() < 34 || t.u(0, 2) != 1) return 0;
  const std::uint64_t list = t.u(14, 4);
  layer_list = t.u(18, 4);
  if (!list) return 0;
  std::uint64_t lo = 0, hi = t.u(list, 4);
  hi = std::min<std::uint64_t>(hi, t.size() / 6);
  while (lo < hi) {
    const std::uint64_t mid = (lo + hi) / 2, record = list + 4 + 6 * mid;
    const unsigned id = t.u(record, 2);
    if (id < glyph) lo = mid + 1;
    else if (id > glyph) hi = mid;
    else return t.ok() ? list + t.u(record + 2, 4) : 0;
  }
  return 0;
}

using Pixel = std::array<double, 4>;  // premultiplied r, g, b, a in [0, 1]

// An affine map x' = xx x + xy y + dx, y' = yx x + yy y + dy.
struct Affine {
  double xx = 1, xy = 0, dx = 0, yx = 0, yy = 1, dy = 0;
  Vec2 apply(Vec2 p) const { return {xx * p.x + xy * p.y + dx, yx * p.x + yy * p.y + dy}; }
  Affine then(const Affine& inner) const {  // this ∘ inner: inner first
    return {xx * inner.xx + xy * inner.yx, xx * inner.xy + xy * inner.yy, xx * inner.dx + xy * inner.dy + dx,
            yx * inner.xx + yy * inner.yx, yx * inner.xy + yy * inner.yy, yx * inner.dx + yy * inner.dy + dy};
  }
  std::optional<Affine> inverse() const {
    const double det = xx * yy - xy * yx;
    if (!(std::fabs(det) > 1e-12)) return std::nullopt;
    const Affine i{yy / det, -xy / det, 0, -yx / det, xx / det, 0};
    return Affine{i.xx, i.xy, -(i.xx * dx + i.xy * dy), i.yx, i.yy, -(i.yx * dx + i.yy * dy)};
  }
};

// A map from font units to canvas pixels that a paint may use: finite, and no coefficient beyond
// kMaxPaintMapCoefficient. Nested transforms (20 skews of 90 degrees, tan = 1.6e16) overflow to infinity
// and then NaN, which no clamp stops; a paint under such a map is left out (and the glyph refused).
constexpr double kMaxPaintMapCoefficient = 1e9;
bool bounded(const Affine& m) {
  for (const double v : {m.xx, m.xy, m.dx, m.yx, m.yy, m.dy})
    if (!(std::fabs(v) <= kMaxPaintMapCoefficient)) return false;
  return true;
}

Affine translation(double x, double y) { return {1, 0, x, 0, 1, y}; }
Affine about(const Affine& m, double cx, double cy) { return translation(cx, cy).then(m).then(translation(-cx, -cy)); }

struct Stop {
  double offset;
  Pixel color;  // premultiplied
};

enum Extend { kPad = 0, kRepeat = 1, kReflect = 2 };

class Graph {
 public:
  using Surface = std::vector<Pixel>;

  Graph(Font& font, Table& table, std::uint64_t layer_list, const PaintOptions& o, int width, int height)
      : font_(font), t_(table), layer_list_(layer_list), o_(o), width_(width), height_(height), palette_(font, o.palette) {}

  // Whether a limit left a node out (kMaxPaintDepth, kMaxPaintNodes, kMaxPaintPixels, kMaxPaintLivePixels,
  // or a map past kMaxPaintMapCoefficient): a cycle, a hostile graph, or a canvas too large at the size.
  bool cut() const { return cut_; }

  // The paint at `at` under the map from font units to canvas pixels (y up, from the bottom left).
  Surface paint(std::uint64_t at, const Affine& m, int depth) {
    Surface out(static_cast<std::size_t>(width_) * height_, Pixel{});
    work_ += static_cast<long>(out.size());
    if (!at) return out;
    if (!bounded(m) || depth > kMaxPaintDepth || ++nodes_ > kMaxPaintNodes || work_ > kMaxPaintPixels ||
        static_cast<long>(out.size()) * (depth + 1) > kMaxPaintLivePixels) {
      cut_ = true;  // a part left out: the glyph is refused, not drawn wrong
      return out;
    }
    auto child = [&](std::uint64_t field) { const std::uint32_t off = t_.u(field, 3); return off ? at + off : 0; };
    const unsigned format = t_.u(at, 1);
    switch (format) {
      case 1: {  // PaintColrLayers
        const unsigned count = t_.u(at + 1, 1);
        const std::uint64_t first = t_.u(at + 2, 4);
        for (std::uint64_t i = first; i < first + count && layer_list_ && nodes_ <= kMaxPaintNodes; ++i) {
          if (i >= t_.u(layer_list_, 4)) break;
          composite(paint(layer_list_ + t_.u(layer_list_ + 4 + 4 * i, 4), m, depth + 1), out, kSrcOver);
        }
        break;
      }
      case 2: case 3:  // PaintSolid, PaintVarSolid
        std::fill(out.begin(), out.end(), color(t_.u(at + 1, 2), t_.f2dot14(at + 3)));
        break;
      case 4: case 5: {  // PaintLinearGradient
        const Vec2 p0{t_.fword(at + 4), t_.fword(at + 6)}, p1{t_.fword(at + 8), t_.fword(at + 10)}, p2{t_.fword(at + 12), t_.fword(at + 14)};
        // The gradient runs along p0 -> p1 made perpendicular to p0 -> p2 (the spec's rotation of the gradient).
        const Vec2 v = p2 - p0;
        Vec2 d = p1 - p0;
        if (dot(v, v) > 0) d = d - v * (dot(d, v) / dot(v, v));
        const double dd = dot(d, d);
        gradient(out, child(at + 1), format == 5, m, [&](Vec2 q) { return dd > 0 ? std::optional<double>(dot(q - p0, d) / dd) : std::nullopt; });
        break;
      }
      case 6: case 7: {  // PaintRadialGradient
        const Vec2 c0{t_.fword(at + 4), t_.fword(at + 6)}, c1{t_.fword(at + 10), t_.fword(at + 12)};
        const double r0 = t_.u(at + 8, 2), r1 = t_.u(at + 14, 2);
        gradient(out, child(at + 1), format == 7, m, [&](Vec2 q) { return conical(q, c0, r0, c1, r1); });
        break;
      }
      case 8: case 9: {  // PaintSweepGradient: angles biased by one half turn, counter-clockwise from +x
        const Vec2 c{t_.fword(at + 4), t_.fword(at + 6)};
        const double start = (t_.f2dot14(at + 8) + 1) * 180, end = (t_.f2dot14(at + 10) + 1) * 180;
        gradient(out, child(at + 1), format == 9, m, [&](Vec2 q) -> std::optional<double> {
          if (end == start) return std::nullopt;
          double a = std::atan2(q.y - c.y, q.x - c.x) * 180 / std::numbers::pi;
          if (a < 0) a += 360;
          return (a - start) / (end - start);
        });
        break;
      }
      case 10: {  // PaintGlyph: the child inside the glyph's outline
        const std::vector<double> mask = coverage(t_.u(at + 4, 2), m);
        const Surface inside = paint(child(at + 1), m, depth + 1);
        for (std::size_t i = 0; i < out.size(); ++i)
          for (std::size_t k = 0; k < 4; ++k) out[i][k] = inside[i][k] * mask[i];
        break;
      }
      case 11: {  // PaintColrGlyph
        std::uint64_t layers = 0;
        out = paint(base_paint(t_, t_.u(at + 1, 2), layers), m, depth + 1);
        break;
      }
      case 12: case 13: {  // PaintTransform: an Affine2x3 of Fixed xx, yx, xy, yy, dx, dy
        const std::uint64_t a = child(at + 4);
        if (!a) break;
        out = paint(child(at + 1), m.then({t_.fixed(a), t_.fixed(a + 8), t_.fixed(a + 16), t_.fixed(a + 4), t_.fixed(a + 12), t_.fixed(a + 20)}), depth + 1);
        break;
      }
      case 14: case 15:  // PaintTranslate
        out = paint(child(at + 1), m.then(translation(t_.fword(at + 4), t_.fword(at + 6))), depth + 1);
        break;
      case 16: case 17: case 18: case 19: case 20: case 21: case 22: case 23: {  // PaintScale: plain, around a centre, uniform
        const bool uniform = format >= 20, centred = format == 18 || format == 19 || format >= 22;
        const double sx = t_.f2dot14(at + 4), sy = uniform ? sx : t_.f2dot14(at + 6);
        const std::uint64_t centre = at + (uniform ? 6 : 8);
        const double cx = centred ? t_.fword(centre) : 0, cy = centred ? t_.fword(centre + 2) : 0;
        out = paint(child(at + 1), m.then(about({sx, 0, 0, 0, sy, 0}, cx, cy)), depth + 1);
        break;
      }
      case 24: case 25: case 26: case 27: {  // PaintRotate, counter-clockwise, about the origin or a centre
        const double a = t_.f2dot14(at + 4) * std::numbers::pi;
        const bool centred = format >= 26;
        const double cx = centred ? t_.fword(at + 6) : 0, cy = centred ? t_.fword(at + 8) : 0;
        out = paint(child(at + 1), m.then(about({std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0}, cx, cy)), depth + 1);
        break;
      }
      case 28: case 29: case 30: case 31: {  // PaintSkew: x' = x - tan(x angle) y, y' = y + tan(y angle) x
        const double ax = t_.f2dot14(at + 4) * std::numbers::pi, ay = t_.f2dot14(at + 6) * std::numbers::pi;
        const bool centred = format >= 30;
        const double cx = centred ? t_.fword(at + 8) : 0, cy = centred ? t_.fword(at + 10) : 0;
        out = paint(child(at + 1), m.then(about({1, -std::tan(ax), 0, std::tan(ay), 1, 0}, cx, cy)), depth + 1);
        break;
      }
      case 32: {  // PaintComposite: source (mode) backdrop
        out = paint(child(at + 5), m, depth + 1);
        composite(paint(child(at + 1), m, depth + 1), out, static_cast<int>(t_.u(at + 4, 1)));
        break;
      }
      default:
        break;
    }
    if (!t_.ok()) std::fill(out.begin(), out.end(), Pixel{});  // a paint that reads past the table draws nothing
    return out;
  }

 private:
  static constexpr int kSrcOver = 3;

  Pixel color(unsigned index, double alpha) const {
    const Rgba c = palette_.at(index).value_or(o_.foreground);
    const double a = c.a / 255.0 * std::clamp(alpha, 0.0, 1.0);
    return {c.r / 255.0 * a, c.g / 255.0 * a, c.b / 255.0 * a, a};
  }

  // The colour line (a VarColorLine's stops are 4 bytes longer) at t with its extend mode.
  template <class T>
  void gradient(Surface& out, std::uint64_t line, bool variable, const Affine& m, T t_of) {
    if (!line) return;
    const int extend = static_cast<int>(t_.u(line, 1));
    const unsigned count = std::min<unsigned>(t_.u(line + 1, 2), 256);
    std::vector<Stop> stops;
    for (unsigned i = 0; i < count; ++i) {
      const std::uint64_t s = line + 3 + (variable ? 10 : 6) * static_cast<std::uint64_t>(i);
      stops.push_back({t_.f2dot14(s), color(t_.u(s + 2, 2), t_.f2dot14(s + 4))});
    }
    if (stops.empty() || !t_.ok()) return;
    std::stable_sort(stops.begin(), stops.end(), [](const Stop& a, const Stop& b) { return a.offset < b.offset; });
    const std::optional<Affine> to_font = m.inverse();
    if (!to_font) return;
    // A gradient costs each pixel a search of its stops: charged so, the budget bounds time, not nodes.
    int search = 1;
    while ((std::size_t{1} << search) <= stops.size()) ++search;
    work_ += static_cast<long>(out.size()) * search;
    if (work_ > kMaxPaintPixels) {
      cut_ = true;
      return;
    }
    const double first = stops.front().offset, span = stops.back().offset - first;
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x) {
        const std::optional<double> t0 = t_of(to_font->apply({x + 0.5, height_ - (y + 0.5)}));
        if (!t0 || !std::isfinite(*t0)) continue;
        double t = *t0;
        if (span > 0 && extend != kPad) {
          double u = (t - first) / span;
          if (extend == kRepeat) u -= std::floor(u);
          else u = std::fabs(u - 2 * std::floor(u / 2 + 0.5));  // reflect: a triangle wave
          t = first + u * span;
        }
        out[static_cast<std::size_t>(y) * width_ + x] = at(stops, t);
      }
  }

  // The colour at t between the first stop at or after it and the one before (stops sorted by offset).
  static Pixel at(const std::vector<Stop>& stops, double t) {
    if (t <= stops.front().offset) return stops.front().color;
    const auto it = std::lower_bound(stops.begin() + 1, stops.end(), t, [](const Stop& s, double v) { return s.offset < v; });
    if (it == stops.end()) return stops.back().color;
    const Stop &a = it[-1], &b = *it;
    const double f = b.offset > a.offset ? (t - a.offset) / (b.offset - a.offset) : 1;
    Pixel c;
    for (std::size_t k = 0; k < 4; ++k) c[k] = a.color[k] + (b.color[k] - a.color[k]) * f;
    return c;
  }

  // The two-point conical gradient: the largest t with |q - c(t)| = r(t) and r(t) >= 0.
  static std::optional<double> conical(Vec2 q, Vec2 c0, double r0, Vec2 c1, double r1) {
    const Vec2 dc = c1 - c0, pq = q - c0;
    const double dr = r1 - r0;
    const double a = dot(dc, dc) - dr * dr, b = -2 * (dot(pq, dc) + r0 * dr), c = dot(pq, pq) - r0 * r0;
    auto valid = [&](double t) { return r0 + t * dr >= 0; };
    if (std::fabs(a) < 1e-9) {
      if (std::fabs(b) < 1e-12) return std::nullopt;
      const double t = -c / b;
      return valid(t) ? std::optional<double>(t) : std::nullopt;
    }
    const double disc = b * b - 4 * a * c;
    if (disc < 0) return std::nullopt;
    const double s = std::sqrt(disc), hi = std::max((-b + s) / (2 * a), (-b - s) / (2 * a)), lo = std::min((-b + s) / (2 * a), (-b - s) / (2 * a));
    if (valid(hi)) return hi;
    if (valid(lo)) return lo;
    return std::nullopt;
  }

  // The glyph's outline under m, filled exactly by our filler: coverage in [0, 1] per pixel.
  std::vector<double> coverage(unsigned glyph, const Affine& m) {
    std::vector<double> mask(static_cast<std::size_t>(width_) * height_, 0.0);
    if (glyph >= static_cast<unsigned>(font_.num_glyphs())) return mask;
    FT_Outline& ft = font_.load_unscaled(glyph);
    for (int i = 0; i < ft.n_points; ++i) {  // font units to 26.6 canvas pixels (y up), point by point
      const Vec2 q = m.apply({double(ft.points[i].x), double(ft.points[i].y)});
      ft.points[i] = {static_cast<FT_Pos>(std::llround(std::clamp(q.x, -1e6, 1e6) * 64)), static_cast<FT_Pos>(std::llround(std::clamp(q.y, -1e6, 1e6) * 64))};
    }
    Outline outline;
    convert_outline(ft, Placement{width_, height_, GlyphOrigin::from_pixels({0, double(height_)})}, outline);
    GrayImage image(width_, height_);
    renderer_.render(outline, o_.flattening, image);
    for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = image.pixels()[i] / 255.0;
    return mask;
  }

  // dst = src (mode) dst, premultiplied (the modes of COLR v1: Porter-Duff, then W3C blend modes).
  static void composite(const Surface& src, Surface& dst, int mode) {
    for (std::size_t i = 0; i < dst.size(); ++i) dst[i] = combine(src[i], dst[i], mode);
  }

  static Pixel combine(const Pixel& s, const Pixel& d, int mode) {
    const double sa = s[3], da = d[3];
    auto porter_duff = [&](double fs, double fd) {
      Pixel o;
      for (std::size_t k = 0; k < 4; ++k) o[k] = s[k] * fs + d[k] * fd;
      return o;
    };
    switch (mode) {
      case 0: return {0, 0, 0, 0};             // clear
      case 1: return s;                        // source
      case 2: return d;                        // destination
      case 3: return porter_duff(1, 1 - sa);   // source over
      case 4: return porter_duff(1 - da, 1);   // destination over
      case 5: return porter_duff(da, 0);       // source in
      case 6: return porter_duff(0, sa);       // destination in
      case 7: return porter_duff(1 - da, 0);   // source out
      case 8: return porter_duff(0, 1 - sa);   // destination out
      case 9: return porter_duff(da, 1 - sa);  // source atop
      case 10: return porter_duff(1 - da, sa); // destination atop
      case 11: return porter_duff(1 - da, 1 - sa);  // xor
      case 12: {                               // plus
        Pixel o;
        for (std::size_t k = 0; k < 4; ++k) o[k] = std::min(1.0, s[k] + d[k]);
        return o;
      }
      default: break;
    }
    // Blend modes: B(cb, cs) on unpremultiplied colours, then source-over with it.
    std::array<double, 3> cs{}, cb{};
    for (std::size_t k = 0; k < 3; ++k) {
      cs[k] = sa > 0 ? s[k] / sa : 0;
      cb[k] = da > 0 ? d[k] / da : 0;
    }
    const std::array<double, 3> b = blend(cb, cs, mode);
    Pixel o;
    for (std::size_t k = 0; k < 3; ++k) o[k] = (1 - da) * s[k] + (1 - sa) * d[k] + sa * da * b[k];
    o[3] = sa + da - sa * da;
    return o;
  }

  static std::array<double, 3> blend(const std::array<double, 3>& cb, const std::array<double, 3>& cs, int mode) {
    auto separable = [&](auto f) { return std::array<double, 3>{f(cb[0], cs[0]), f(cb[1], cs[1]), f(cb[2], cs[2])}; };
    auto multiply = [](double b, double s) { return b * s; };
    auto screen = [](double b, double s) { return b + s - b * s; };
    auto hard_light = [&](double b, double s) { return s <= 0.5 ? multiply(b, 2 * s) : screen(b, 2 * s - 1); };
    auto lum = [](const std::array<double, 3>& c) { return 0.3 * c[0] + 0.59 * c[1] + 0.11 * c[2]; };
    auto set_lum = [&](std::array<double, 3> c, double l) {
      const double shift = l - lum(c);
      for (double& v : c) v += shift;
      const double l2 = lum(c), n = std::min({c[0], c[1], c[2]}), x = std::max({c[0], c[1], c[2]});
      for (double& v : c) {
        if (n < 0) v = l2 + (v - l2) * l2 / (l2 - n);
        if (x > 1) v = l2 + (v - l2) * (1 - l2) / (x - l2);
      }
      return c;
    };
    auto sat = [](const std::array<double, 3>& c) { return std::max({c[0], c[1], c[2]}) - std::min({c[0], c[1], c[2]}); };
    auto set_sat = [](std::array<double, 3> c, double s) {
      std::array<double*, 3> o{&c[0], &c[1], &c[2]};
      std::sort(o.begin(), o.end(), [](double* a, double* b) { return *a < *b; });
      if (*o[2] > *o[0]) {
        *o[1] = (*o[1] - *o[0]) * s / (*o[2] - *o[0]);
        *o[2] = s;
      } else {
        *o[1] = *o[2] = 0;
      }
      *o[0] = 0;
      return c;
    };
    switch (mode) {
      case 13: return separable(screen);
      case 14: return separable([&](double b, double s) { return hard_light(s, b); });  // overlay
      case 15: return separable([](double b, double s) { return std::min(b, s); });    // darken
      case 16: return separable([](double b, double s) { return std::max(b, s); });    // lighten
      case 17: return separable([](double b, double s) { return b == 0 ? 0 : s >= 1 ? 1 : std::min(1.0, b / (1 - s)); });  // colour dodge
      case 18: return separable([](double b, double s) { return b >= 1 ? 1 : s <= 0 ? 0 : 1 - std::min(1.0, (1 - b) / s); });  // colour burn
      case 19: return separable(hard_light);
      case 20:  // soft light
        return separable([](double b, double s) {
          if (s <= 0.5) return b - (1 - 2 * s) * b * (1 - b);
          const double dd = b <= 0.25 ? ((16 * b - 12) * b + 4) * b : std::sqrt(b);
          return b + (2 * s - 1) * (dd - b);
        });
      case 21: return separable([](double b, double s) { return std::fabs(b - s); });  // difference
      case 22: return separable([](double b, double s) { return b + s - 2 * b * s; });  // exclusion
      case 23: return separable(multiply);
      case 24: return set_lum(set_sat(cs, sat(cb)), lum(cb));  // hue
      case 25: return set_lum(set_sat(cb, sat(cs)), lum(cb));  // saturation
      case 26: return set_lum(cs, lum(cb));                    // colour
      case 27: return set_lum(cb, lum(cs));                    // luminosity
      default: return cs;                                      // an unknown mode: the source, over
    }
  }

  Font& font_;
  Table& t_;
  std::uint64_t layer_list_;
  const PaintOptions& o_;
  int width_, height_;
  Palette palette_;
  long nodes_ = 0, work_ = 0;
  bool cut_ = false;  // a node was left out by a limit (or a map that overflows)
  Renderer renderer_;
};

}  // namespace

Palette::Palette(Font& font, int index) {
  FT_Palette_Data data{};
  if (FT_Palette_Data_Get(font.face(), &data) != 0 || data.num_palettes == 0) return;
  if (index < 0 || index >= data.num_palettes)
    throw Error("--palette " + std::to_string(index) + ": font '" + font.name() + "' has palettes 0.." + std::to_string(data.num_palettes - 1));
  if (FT_Palette_Select(font.face(), static_cast<FT_UShort>(index), &colors_) != 0) colors_ = nullptr;
  entries_ = data.num_palette_entries;
}

std::optional<Rgba> Palette::at(unsigned entry) const {
  if (entry == 0xFFFF || !colors_ || entry >= entries_) return std::nullopt;
  const FT_Color p = colors_[entry];
  return Rgba{p.red, p.green, p.blue, p.alpha};
}

Error colour_glyph_refused(const Font& font, unsigned glyph, const std::string& what) {
  return Error("font '" + font.name() + "': glyph " + std::to_string(glyph) + "'s " + what + ": not drawn");
}

bool has_colr_v1(const Font& font, unsigned glyph) {
  Table t(font.face());
  std::uint64_t layers = 0;
  return base_paint(t, glyph, layers) != 0;
}

std::optional<ColorGlyph> paint_colr_v1(Font& font, unsigned glyph, Vec2 phase, const PaintOptions& o) {
  FT_Face face = font.face();
  Table table(face);
  std::uint64_t layers = 0;
  const std::uint64_t root = base_paint(table, glyph, layers);
  if (!root) return std::nullopt;
  // The canvas: the font's box at the size, around the pen at its phase (a paint may reach anywhere in it).
  const double scale = font.pixel_size() / std::max<FT_UShort>(1, face->units_per_EM);
  ColorGlyph out;
  out.left = static_cast<int>(std::floor(face->bbox.xMin * scale + phase.x)) - 1;
  out.top = static_cast<int>(std::floor(-face->bbox.yMax * scale + phase.y)) - 1;
  const int width = static_cast<int>(std::ceil(face->bbox.xMax * scale + phase.x)) - out.left + 1;
  const int height = static_cast<int>(std::ceil(-face->bbox.yMin * scale + phase.y)) - out.top + 1;
  check_canvas_size(width, height);
  // Checked before any surface is made (each is 32 bytes a pixel): past it the glyph is refused, never
  // drawn as nothing without a word; text draws it as .notdef and warns.
  if (static_cast<long>(width) * height > kMaxPaintLivePixels)
    throw colour_glyph_refused(font, glyph, "COLR v1 canvas (the font's box) is " + std::to_string(width) + "x" + std::to_string(height) +
                                                " px at " + std::to_string(std::lround(font.pixel_size())) + " px, over the limit of " +
                                                std::to_string(kMaxPaintLivePixels) + " pixels (2048x2048)");
  // Font units (y up) to canvas pixels, y up from the bottom left: the pen lies phase.x - left across and
  // top - phase.y down from the top left.
  const Affine to_canvas{scale, 0, phase.x - out.left, 0, scale, height - (phase.y - out.top)};
  Graph graph(font, table, layers, o, width, height);
  const Graph::Surface surface = graph.paint(root, to_canvas, 0);
  if (graph.cut())
    throw colour_glyph_refused(font, glyph, "COLR v1 paint graph passes the limits at " + std::to_string(std::lround(font.pixel_size())) +
                                                " px (depth " + std::to_string(kMaxPaintDepth) + ", " + std::to_string(kMaxPaintNodes) +
                                                " nodes, 2^27 pixels of work, 2^22 pixels held at once, a finite map)");
  out.pixels = RgbaImage(width, height);
  auto byte = [](double v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const Pixel& p = surface[static_cast<std::size_t>(y) * width + x];
      out.pixels.at(x, y) = {byte(p[0]), byte(p[1]), byte(p[2]), byte(p[3])};
    }
  return out;
}

}  // namespace glyphscan
