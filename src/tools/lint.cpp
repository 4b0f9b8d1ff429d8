#include "glyphscan/font/freetype.hpp"
#include "glyphscan/tools/lint.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <optional>
#include <tuple>

#include FT_SFNT_NAMES_H
#include FT_TRUETYPE_IDS_H
#include FT_TRUETYPE_TABLES_H

#include "glyphscan/font/json.hpp"
#include "glyphscan/font/parallel.hpp"
#include "glyphscan/raster/bezier.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/flatten.hpp"
#include "glyphscan/raster/intersect.hpp"
#include "glyphscan/tools/spline.hpp"

namespace glyphscan {

bool LintResult::has_error() const {
  for (const LintIssue& i : issues)
    if (i.severity == "error") return true;
  return false;
}

namespace {

Bezier bezier_of(const Segment& s) {
  Bezier b;
  for (int k = 0; k <= s.degree(); ++k) b.points.push_back(s.p[k]);
  return b;
}

// Positions as the font stores them: its points are integers (or exact halves, implied points) and print
// as they are; a computed position (a crossing) to the hundredth of a unit, not to 17 digits.
Vec2 reported(Vec2 p) { return {std::round(p.x * 100) / 100, std::round(p.y * 100) / 100}; }
std::string coords(Vec2 p) {
  p = reported(p);
  return "(" + exact_number(p.x) + ", " + exact_number(p.y) + ")";
}
std::string units(double v) {
  const std::string n = exact_number(std::round(v * 10) / 10);
  return n + (n == "1" ? " unit" : " units");
}

// Winding number of p around a contour (flattened finely in font units).
int winding(const std::vector<Segment>& contour, Vec2 p) {
  Outline o;
  if (contour.empty()) return 0;
  o.move_to(contour.front().p[0]);
  for (const Segment& s : contour) {
    if (s.kind == SegmentKind::Line) o.line_to(s.p[1]);
    if (s.kind == SegmentKind::Quad) o.quad_to(s.p[1], s.p[2]);
    if (s.kind == SegmentKind::Cubic) o.cubic_to(s.p[1], s.p[2], s.p[3]);
  }
  Polygons poly;
  constexpr double kWindingTolerance = 0.05;  // font units
  flatten(o, kWindingTolerance, poly);
  int w = 0;
  for (std::size_t i = 0; i < poly.count(); ++i) {
    const auto pts = poly.polygon(i);
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const Vec2 a = pts[k], b = pts[(k + 1) % pts.size()];
      if (a.y <= p.y && b.y > p.y && cross(b - a, p - a) > 0) ++w;
      if (a.y > p.y && b.y <= p.y && cross(b - a, p - a) < 0) --w;
    }
  }
  return w;
}

// A contour's segments of non-zero length as curves with their control boxes, for the pair tests. Zero-length
// segments (from duplicate points) would make true neighbours look apart. Two curves can meet only where their
// boxes do, and most pairs of a big glyph are far apart: the box test spares intersect() (lint of a 29k-glyph CJK
// font went from 33 s to a few).
struct BoxedCurves {
  std::vector<const Segment*> segments;
  std::vector<Bezier> curves;
  std::vector<Rect> boxes;
  Rect box;
};

BoxedCurves boxed_curves(const ContourInfo& c) {
  BoxedCurves b;
  for (const Segment& seg : c.segments) {
    bool degenerate = true;
    for (int k = 1; k <= seg.degree(); ++k) degenerate &= seg.p[k] == seg.p[0];
    if (degenerate) continue;
    b.segments.push_back(&seg);
    b.curves.push_back(bezier_of(seg));
    b.boxes.push_back(control_box(b.curves.back()));
    b.box.include(b.boxes.back());
  }
  return b;
}

// The raw point index nearest to a position on a contour, for reporting (the first in the contour's order
// among equally near ones). Most reports are at a segment's end, an exact position: found by bisection of
// the points sorted by position, so that 60,000 reports on a 30,000-point contour do not each scan it
// (9.4 s before); any other position by a scan.
class PointFinder {
 public:
  explicit PointFinder(const ContourInfo& c) : contour_(c) {
    for (std::size_t i = 0; i < c.points.size(); ++i) sorted_.push_back({double(c.points[i].x), double(c.points[i].y), i});
    std::sort(sorted_.begin(), sorted_.end(), [](const Key& a, const Key& b) { return std::tie(a.x, a.y, a.order) < std::tie(b.x, b.y, b.order); });
  }
  int operator()(Vec2 at) const {
    const auto it = std::lower_bound(sorted_.begin(), sorted_.end(), at, [](const Key& k, Vec2 v) { return std::tie(k.x, k.y) < std::tie(v.x, v.y); });
    if (it != sorted_.end() && it->x == at.x && it->y == at.y) return contour_.points[it->order].index;
    int best = -1;
    double d = 1e300;
    for (const RawPoint& p : contour_.points) {
      const double e = distance(Vec2{double(p.x), double(p.y)}, at);
      if (e < d) {
        d = e;
        best = p.index;
      }
    }
    return best;
  }

 private:
  struct Key {
    double x, y;
    std::size_t order;
  };
  const ContourInfo& contour_;
  std::vector<Key> sorted_;
};

// fontbakery's thresholds (Lib/fontbakery/checks/outline.py: ALIGNMENT_MISS_EPSILON, SHORT_PATH_EPSILON,
// SHORT_PATH_ABSOLUTE_EPSILON, COLINEAR_EPSILON, JAG_ANGLE, and outline_semi_vertical's 0.5 degrees).
constexpr double kAlignmentMissUnits = 2;
constexpr double kShortSegmentShare = 0.006;
constexpr double kShortSegmentUnits = 3;
constexpr double kColinearRad = 0.1;
constexpr double kJaggyRad = 0.25;
constexpr double kSemiVerticalDeg = 0.5;
constexpr double kDegrees = 180 / std::numbers::pi;
constexpr int kFalsePositiveCutoff = 100;
// The checks fontbakery passes when they fire more than kFalsePositiveCutoff times (FALSE_POSITIVE_CUTOFF).
const std::set<std::string> kCutoffChecks = {"alignment-miss", "short-segment", "colinear"};

// A segment's arc length: a line's exactly, a curve's by 5-point Gauss-Legendre on each quarter of its
// parameter range (the speed |B'(t)| of a font curve is smooth: far within a hundredth of a unit).
double segment_length(const Segment& s) {
  if (s.kind == SegmentKind::Line) return length(s.end() - s.start());
  static constexpr double kNodes[5] = {0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640, 0.9061798459386640};
  static constexpr double kWeights[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891, 0.2369268850561891};
  Bezier b;
  for (int k = 0; k <= s.degree(); ++k) b.points.push_back(s.p[k]);
  const Bezier speed = derivative(b);
  constexpr int kPieces = 4;
  double total = 0;
  for (int piece = 0; piece < kPieces; ++piece)
    for (int k = 0; k < 5; ++k) {
      const double t = (piece + 0.5 + kNodes[k] / 2) / kPieces;
      total += kWeights[k] / 2 / kPieces * length(eval(speed, t));
    }
  return total;
}

// The directions leaving a join: back along the segment that ends there, ahead along the one that starts
// there (the first control point that differs from the join).
Vec2 leaving_end(const Segment& s) {
  for (int k = s.degree() - 1; k >= 0; --k)
    if (s.p[k] != s.end()) return s.p[k] - s.end();
  return {};
}
Vec2 leaving_start(const Segment& s) {
  for (int k = 1; k <= s.degree(); ++k)
    if (s.p[k] != s.start()) return s.p[k] - s.start();
  return {};
}

// How a contour passes through a point where two of its curves (or two contours) meet: the directions it
// leaves the point in, back the way it came and ahead. At a join these are the two segments'; inside a
// curve, its tangent both ways. `near`: how close to a segment's end the point counts as the join.
struct Pass {
  Vec2 back, ahead;
};
Pass pass_at(const BoxedCurves& b, std::size_t i, double t, Vec2 at, double near) {
  const std::size_t n = b.curves.size();
  const Segment& s = *b.segments[i];
  if (distance(at, s.end()) < near) return {leaving_end(s), leaving_start(*b.segments[(i + 1) % n])};
  if (distance(at, s.start()) < near) return {leaving_end(*b.segments[(i + n - 1) % n]), leaving_start(s)};
  const Vec2 d = eval(derivative(b.curves[i]), t);
  return {-d, d};
}

// Whether two passes through one point cross: the second enters on one side of the first and leaves on the
// other, i.e. exactly one of its directions lies strictly inside the angle the first turns through
// (counter-clockwise from back to ahead). Where they run along each other the same way (coincident edges,
// curves tangent and turning the same way) one side is covered twice: that counts as crossing too. Passes
// that only meet there (a checkerboard's corners, edges shared the opposite way round) touch: no region is
// covered twice.
bool passes_cross(const Pass& a, const Pass& b) {
  constexpr double kTurn = 2 * std::numbers::pi;
  constexpr double kSameDirectionRad = 1e-6;
  auto turn_from = [&](Vec2 from, Vec2 to) {
    double d = std::atan2(to.y, to.x) - std::atan2(from.y, from.x);
    if (d < 0) d += kTurn;
    return d;
  };
  const double span = turn_from(a.back, a.ahead);
  auto side = [&](Vec2 v) {
    const double d = turn_from(a.back, v);
    if (d < kSameDirectionRad || kTurn - d < kSameDirectionRad || std::fabs(d - span) < kSameDirectionRad) return 0;
    return d < span ? 1 : -1;
  };
  auto same = [&](Vec2 u, Vec2 v) {
    const double d = turn_from(u, v);
    return d < kSameDirectionRad || kTurn - d < kSameDirectionRad;
  };
  if (same(a.ahead, b.ahead) || same(a.back, b.back)) return true;
  const int back = side(b.back), ahead = side(b.ahead);
  return back != 0 && ahead != 0 && back != ahead;
}

}  // namespace

// fontbakery's is_italic: the OS/2 or head italic bit, "italic" in the full name, or a slanted post table.
bool is_italic_font(FT_Face face) {
  const auto* os2 = static_cast<const TT_OS2*>(FT_Get_Sfnt_Table(face, FT_SFNT_OS2));
  const auto* head = static_cast<const TT_Header*>(FT_Get_Sfnt_Table(face, FT_SFNT_HEAD));
  const auto* post = static_cast<const TT_Postscript*>(FT_Get_Sfnt_Table(face, FT_SFNT_POST));
  if ((os2 && os2->version != 0xFFFF && (os2->fsSelection & 1)) || (head && (head->Mac_Style & 2)) || (post && post->italicAngle != 0))
    return true;
  for (FT_UInt i = 0, n = FT_Get_Sfnt_Name_Count(face); i < n; ++i) {
    FT_SfntName name;
    if (FT_Get_Sfnt_Name(face, i, &name) != 0 || name.name_id != TT_NAME_ID_FULL_NAME) continue;
    std::string ascii;  // UTF-16 or single-byte: its ASCII letters, lower-cased, are enough to find a word
    for (FT_UInt k = 0; k < name.string_len; ++k)
      if (name.string[k] >= 0x20 && name.string[k] < 0x7f) ascii += static_cast<char>(std::tolower(name.string[k]));
    if (ascii.find("italic") != std::string::npos) return true;
  }
  return false;
}

LintResult lint_contours(const std::vector<ContourInfo>& contours, bool outer_clockwise, int units_per_em,
                         const LintOptions& o, unsigned glyph) {
  LintResult r;
  auto on = [&](const char* check) { return o.checks.count(check) > 0; };
  bool full = false;  // kMaxLintIssues reached: the checks stop
  auto report = [&](const char* check, const char* severity, int contour, int point, Vec2 at, std::string message) {
    if (r.issues.size() >= kMaxLintIssues) {
      full = true;
      return;
    }
    r.issues.push_back({check, severity, glyph, contour, point, reported(at), std::move(message)});
  };
  const double em = std::max(1, units_per_em);
  // Variable fonts overlap contours, and let contours cross themselves, by design (their instances are
  // interpolated from one outline): there, crossings are information.
  const char* crossing_severity = o.variable_font ? "info" : "error";
  const char* touch_severity = o.variable_font ? "info" : "warning";
  // The crossing tests' subdivision work for the whole glyph: a hostile glyph of hundreds of coincident
  // curves would otherwise cost the per-pair budget for each of its pairs (minutes).
  long crossing_budget = kMaxLintCrossingWork;
  // fontbakery runs short-segment, colinear, jaggy and semi-vertical on static fonts only (and
  // semi-vertical on upright ones only): in a variable font they are information here.
  const char* fontbakery_severity = o.variable_font ? "info" : "warning";
  std::vector<BoxedCurves> boxed;
  if (on("self-intersection") || on("overlap") || on("touching"))
    for (const ContourInfo& c : contours) boxed.push_back(boxed_curves(c));

  std::vector<std::optional<PointFinder>> finders(contours.size());  // made on a contour's first report
  auto point_at = [&](std::size_t contour, Vec2 at) {
    if (!finders[contour]) finders[contour].emplace(contours[contour]);
    return (*finders[contour])(at);
  };

  for (std::size_t ci = 0; ci < contours.size() && !full; ++ci) {
    const ContourInfo& c = contours[ci];
    const int cn = static_cast<int>(ci);
    // A single point is legitimate in TrueType (an anchor, or a hinting reference): information. Two enclose nothing.
    if (on("short-contour") && c.points.size() < 3)
      report("short-contour", c.points.size() == 1 ? "info" : "warning", cn, c.points.empty() ? -1 : c.points[0].index,
             c.points.empty() ? Vec2{} : Vec2{double(c.points[0].x), double(c.points[0].y)},
             "contour has " + std::to_string(c.points.size()) + " point" + (c.points.size() == 1 ? "" : "s"));
    // Coinciding neighbours, one finding each: two on-curve points make a zero-length segment (zero-length);
    // an off-curve point on its on-curve neighbour is a retracted handle, harmless (retracted-handle, info);
    // two off-curve points at one place are duplicate-point. Points of a zero-length curve are its finding.
    std::set<std::pair<double, double>> zero_at;
    if (on("zero-length") && c.points.size() >= 3)  // shorter ones are short-contour's
      for (const Segment& s : c.segments) {
        bool degenerate = true;
        for (int k = 1; k <= s.degree(); ++k) degenerate &= s.p[k] == s.p[0];
        if (!degenerate) continue;
        zero_at.insert({s.p[0].x, s.p[0].y});
        report("zero-length", "warning", cn, point_at(ci, s.p[0]), s.p[0],
               std::string(s.kind == SegmentKind::Line ? "line" : "curve") + " of zero length at " + coords(s.p[0]));
      }
    if ((on("duplicate-point") || on("retracted-handle")) && c.points.size() > 1)
      for (std::size_t i = 0; i < c.points.size(); ++i) {
        const RawPoint& a = c.points[i];
        const RawPoint& b = c.points[(i + 1) % c.points.size()];
        const bool a_on = a.tag == "on", b_on = b.tag == "on";
        if (a.x != b.x || a.y != b.y || (a_on && b_on) || zero_at.count({double(b.x), double(b.y)})) continue;
        const Vec2 at{double(b.x), double(b.y)};
        if (a_on != b_on && on("retracted-handle"))
          report("retracted-handle", "info", cn, a_on ? b.index : a.index, at,
                 "off-curve point " + std::to_string(a_on ? b.index : a.index) + " lies on its on-curve neighbour " +
                     std::to_string(a_on ? a.index : b.index) + " at " + coords(at));
        if (!a_on && !b_on && on("duplicate-point"))
          report("duplicate-point", "warning", cn, b.index, at,
                 "off-curve points " + std::to_string(a.index) + " and " + std::to_string(b.index) + " coincide at " + coords(at));
      }
    // Tiny: little net area and a small box too (a bow-tie nets zero but is not tiny).
    const double tiny = o.tiny_area_per_em2 * em * em;
    Rect box;
    for (const RawPoint& p : c.points) box.include(Vec2{double(p.x), double(p.y)});
    constexpr double kTinyBoxFactor = 1000;
    if (on("tiny-contour") && c.points.size() >= 3 && std::fabs(c.signed_area) < tiny && box.width() * box.height() < kTinyBoxFactor * tiny)
      report("tiny-contour", "warning", cn, c.points[0].index, {double(c.points[0].x), double(c.points[0].y)},
             "contour encloses only " + std::to_string(std::fabs(c.signed_area)) + " units^2");

    // Joins at on-curve points between consecutive segments (the contour is closed).
    const std::size_t n = c.segments.size();
    for (std::size_t i = 0; i < n && n >= 2; ++i) {
      const Segment& a = c.segments[i];
      const Segment& b = c.segments[(i + 1) % n];
      if (a.start() == a.end() || b.start() == b.end()) continue;
      ContinuityTolerance tol;
      tol.angle_deg = o.kink_min_deg;
      tol.relative = 1e-3;
      const JoinReport j = join_continuity(bezier_of(a), bezier_of(b), tol);
      if (j.level == Continuity::None) continue;
      (j.level == Continuity::C0 ? r.joins_c0 : j.level == Continuity::G1 ? r.joins_g1 : r.joins_c1)++;
      // A join off by no more than the rounding of the handles to whole font units is smooth by intent:
      // the tip of either handle lies within kRoundingUnits of the other's tangent line.
      constexpr double kRoundingUnits = 1;
      const Vec2 ha = a.end() - a.p[a.degree() - 1], hb = b.p[1] - b.start();
      const double off = std::min(length(ha) > 0 ? std::fabs(cross(ha / length(ha), hb)) : 1e300,
                                  length(hb) > 0 ? std::fabs(cross(hb / length(hb), ha)) : 1e300);
      const bool lines = a.kind == SegmentKind::Line && b.kind == SegmentKind::Line;  // colinear's, not kink's
      if (on("kink") && !lines && j.level == Continuity::C0 && j.angle_deg < o.kink_max_deg && off > kRoundingUnits) {
        char m[96];
        std::snprintf(m, sizeof m, "the tangents differ by %.2f degrees: nearly smooth", j.angle_deg);
        report("kink", "warning", cn, point_at(ci, a.end()), a.end(), m);
      }
    }

    // fontbakery's checks on this contour's segments and joins; short-segment measures against the contour's
    // own length, as fontbakery's does (its path is one contour).
    double contour_length = 0;
    for (const Segment& s : c.segments) contour_length += segment_length(s);
    const double short_under = std::max(kShortSegmentUnits, kShortSegmentShare * contour_length);
    for (std::size_t i = 0; i < n; ++i) {
      const Segment& a = c.segments[i];
      if (a.start() == a.end()) continue;
      const Vec2 at = a.start();
      // A short line after a curve ends it on purpose (fontbakery's rule): only curves and lines after lines.
      const bool after_line = c.segments[(i + n - 1) % n].kind == SegmentKind::Line;
      const double len = segment_length(a);
      if (on("short-segment") && len < short_under && (after_line || a.kind != SegmentKind::Line))
        report("short-segment", fontbakery_severity, cn, point_at(ci, at), at,
               std::string(a.kind == SegmentKind::Line ? "line" : "curve") + " of " + units(len) + ", under " + units(short_under) +
                   " (3 units, or 0.6% of its contour's " + units(contour_length) + ")");
      if (on("semi-vertical") && !o.italic_font.value_or(false) && a.kind == SegmentKind::Line) {
        const Vec2 d = a.end() - a.start();
        const double off_axis = std::atan2(std::min(std::fabs(d.x), std::fabs(d.y)), std::max(std::fabs(d.x), std::fabs(d.y))) * kDegrees;
        if (off_axis > 0 && off_axis <= kSemiVerticalDeg)
          report("semi-vertical", fontbakery_severity, cn, point_at(ci, at), at,
                 std::string("line ") + (std::fabs(d.x) < std::fabs(d.y) ? "almost vertical" : "almost horizontal") + ", " +
                     exact_number(std::round(off_axis * 100) / 100) + " degrees off, within " + exact_number(kSemiVerticalDeg));
      }
      if (n < 2) continue;
      const Segment& b = c.segments[(i + 1) % n];
      if (b.start() == b.end()) continue;
      const Vec2 back = leaving_end(a), ahead = leaving_start(b);  // both pointing away from the join
      if (length(back) == 0 || length(ahead) == 0) continue;
      const double angle = std::acos(std::clamp(dot(back, ahead) / (length(back) * length(ahead)), -1.0, 1.0));  // at the join
      if (on("colinear") && a.kind == SegmentKind::Line && b.kind == SegmentKind::Line && std::numbers::pi - angle < kColinearRad)
        report("colinear", fontbakery_severity, cn, point_at(ci, a.end()), a.end(),
               "lines turn by " + exact_number(std::round((std::numbers::pi - angle) * kDegrees * 100) / 100) + " degrees, under " +
                   exact_number(std::round(kColinearRad * kDegrees * 100) / 100) + ": a needless point");
      if (on("jaggy") && angle > 0 && angle <= kJaggyRad)
        report("jaggy", fontbakery_severity, cn, point_at(ci, a.end()), a.end(),
               "segments meet at " + exact_number(std::round(angle * kDegrees * 100) / 100) + " degrees, under " +
                   exact_number(std::round(kJaggyRad * kDegrees * 100) / 100) + ": the outline turns back");
    }
    if (on("alignment-miss"))
      for (const RawPoint& p : c.points) {
        if (p.tag != "on") continue;
        for (const AlignmentZone& zone : o.alignment_zones)
          if (const double miss = std::fabs(p.y - zone.y); miss > 0 && miss <= kAlignmentMissUnits) {
            report("alignment-miss", "warning", cn, p.index, {double(p.x), double(p.y)},
                   "y " + std::to_string(p.y) + " is " + units(miss) + " off the " + zone.name + " at " + exact_number(zone.y) +
                       " (within " + units(kAlignmentMissUnits) + ")");
            break;
          }
      }

    if (on("missing-extremum"))
      for (const Segment& s : c.segments) {
        if (s.kind == SegmentKind::Line) continue;
        const Bezier b = bezier_of(s);
        const Bezier d = derivative(b);
        for (int axis = 0; axis < 2; ++axis) {
          std::vector<double> coef;
          for (Vec2 p : d.points) coef.push_back(axis ? p.y : p.x);
          constexpr double kInside = 0.02;  // parameter margin: an extreme at an end point is fine
          for (double t : bernstein_roots(coef, 1e-9)) {
            if (t < kInside || t > 1 - kInside) continue;
            const Vec2 p = eval(b, t);
            const double v = axis ? p.y : p.x, e0 = axis ? s.start().y : s.start().x, e1 = axis ? s.end().y : s.end().x;
            if (v > std::max(e0, e1) + o.extremum_slack || v < std::min(e0, e1) - o.extremum_slack)
              report("missing-extremum", "warning", cn, point_at(ci, p), p,
                     std::string(axis ? "y" : "x") + " extreme at " + coords(p) + " has no on-curve point");
          }
        }
      }

    // Crossings of the contour with itself (error), and places where it only touches itself (warning): a
    // vertex visited twice, as a checkerboard's corners are, or a curve tangent to another part.
    if ((on("self-intersection") || on("touching")) && c.points.size() >= 3) {  // shorter ones are short-contour issues
      const BoxedCurves& b = boxed[ci];
      const std::size_t n = b.curves.size();
      const double near = 1e-3 * em;
      bool crossed = !on("self-intersection"), touched = !on("touching");
      auto found = [&](Vec2 at, bool crossing) {
        if (crossing && !crossed) report("self-intersection", crossing_severity, cn, point_at(ci, at), at, "contour crosses itself at " + coords(at));
        if (!crossing && !touched)
          report("touching", touch_severity, cn, point_at(ci, at), at, "contour touches itself at " + coords(at) + " without crossing");
        (crossing ? crossed : touched) = true;
      };
      for (std::size_t i = 0; i < n && !(crossed && touched); ++i) {
        if (b.curves[i].degree() == 3)
          for (const Intersection& x : self_intersections(b.curves[i])) found(x.point, true);  // a loop
        for (std::size_t k = i + 1; k < n && !(crossed && touched); ++k) {
          if (!b.boxes[i].meets(b.boxes[k])) continue;
          const bool neighbours = k == i + 1 || (i == 0 && k == n - 1);
          for (const Intersection& x : intersect(b.curves[i], b.curves[k], 1e-7, crossing_budget)) {
            // Neighbours meet at their shared end points; only a meeting elsewhere counts.
            const Segment& si = *b.segments[i];
            const Segment& sk = *b.segments[k];
            const bool at_shared = (distance(x.point, si.end()) < near && distance(x.point, sk.start()) < near) ||
                                   (distance(x.point, si.start()) < near && distance(x.point, sk.end()) < near);
            if (neighbours && at_shared) continue;
            found(x.point, passes_cross(pass_at(b, i, x.t, x.point, near), pass_at(b, k, x.u, x.point, near)));
          }
        }
      }
    }
  }

  // Pairs of contours that cross: overlaps, and for the direction check, contours that cannot nest. Pairs
  // that only touch (a shared vertex, curves tangent) are touching's.
  std::set<std::pair<std::size_t, std::size_t>> crossing;
  if (on("overlap") || on("direction") || on("touching"))
    for (std::size_t a = 0; a < contours.size() && !full; ++a)
      for (std::size_t b = a + 1; b < contours.size() && !full; ++b) {
        const BoxedCurves &ca = boxed[a], &cb = boxed[b];
        if (!ca.box.meets(cb.box)) continue;
        const double near = 1e-3 * em;
        std::optional<Vec2> touch;
        bool crossed = false;
        for (std::size_t i = 0; i < ca.curves.size() && !crossed; ++i) {
          if (!ca.boxes[i].meets(cb.box)) continue;
          for (std::size_t k = 0; k < cb.curves.size() && !crossed; ++k) {
            if (!ca.boxes[i].meets(cb.boxes[k])) continue;
            for (const Intersection& x : intersect(ca.curves[i], cb.curves[k], 1e-7, crossing_budget)) {
              if (!passes_cross(pass_at(ca, i, x.t, x.point, near), pass_at(cb, k, x.u, x.point, near))) {
                if (!touch) touch = x.point;
                continue;
              }
              crossing.emplace(a, b);
              if (on("overlap"))
                report("overlap", o.variable_font ? "info" : "warning", static_cast<int>(a), point_at(a, x.point), x.point,
                       "contours " + std::to_string(a) + " and " + std::to_string(b) + " cross at " + coords(x.point));
              crossed = true;
              break;
            }
          }
        }
        if (!crossed && touch && on("touching"))
          report("touching", touch_severity, static_cast<int>(a), point_at(a, *touch), *touch,
                 "contours " + std::to_string(a) + " and " + std::to_string(b) + " touch at " + coords(*touch) + " without crossing");
      }

  if (crossing_budget <= 0 && (on("self-intersection") || on("overlap") || on("touching")))
    report(on("self-intersection") ? "self-intersection" : "overlap", "warning", -1, -1, Vec2{},
           "crossing tests stopped after " + std::to_string(kMaxLintCrossingWork) +
               " subdivision steps (curves running close together over long stretches): later crossings are not reported");

  if (on("direction")) {
    // Depth: how many other contours enclose this one (tested at a point of it); even depth is outer. A
    // contour that crosses this one does not enclose it, whatever the test point says (overlaps).
    int outer_cw = 0, outer_ccw = 0;
    for (std::size_t a = 0; a < contours.size() && !full; ++a) {
      if (contours[a].segments.empty() || contours[a].signed_area == 0) continue;
      const Vec2 probe = eval(bezier_of(contours[a].segments.front()), 0.5);
      int depth = 0;
      for (std::size_t b = 0; b < contours.size(); ++b)
        if (b != a && !crossing.count({std::min(a, b), std::max(a, b)}) && winding(contours[b].segments, probe) != 0) ++depth;
      const bool clockwise = contours[a].signed_area < 0;
      const bool outer = depth % 2 == 0;
      if (outer) (clockwise ? outer_cw : outer_ccw)++;
      const bool expected_clockwise = outer == outer_clockwise;
      if (clockwise != expected_clockwise)
        report("direction", "warning", static_cast<int>(a), contours[a].points.empty() ? -1 : contours[a].points[0].index,
               contours[a].segments.front().p[0],
               std::string(outer ? "outer" : "inner") + " contour runs " + (clockwise ? "clockwise" : "counter-clockwise") +
                   "; the convention here is " + (expected_clockwise ? "clockwise" : "counter-clockwise"));
    }
    if (outer_cw && outer_ccw)
      report("direction", "warning", -1, -1, {}, "outer contours run in both directions (" + std::to_string(outer_cw) +
                                                     " clockwise, " + std::to_string(outer_ccw) + " counter-clockwise)");
  }
  if (full)
    r.issues.push_back({"too-many-issues", "warning", glyph, -1, -1, {},
                        "over " + std::to_string(kMaxLintIssues) + " issues: the rest of this glyph's checks were not run"});
  return r;
}

LintResult lint_glyph(Font& font, unsigned glyph, const LintOptions& options) {
  FT_Outline& raw = font.load_unscaled(glyph);
  if (raw.n_contours > kMaxLintContours) {
    LintResult r;
    r.issues.push_back({"too-large", "error", glyph, -1, -1, {},
                        std::to_string(raw.n_contours) + " contours, over the limit of " + std::to_string(kMaxLintContours) +
                            " (a composite that grows with its depth?): not linted"});
    return r;
  }
  // TrueType outlines run clockwise outside; PostScript-derived ones (CFF, Type 1) counter-clockwise.
  // FreeType marks the second kind with FT_OUTLINE_REVERSE_FILL.
  const bool outer_clockwise = !(raw.flags & FT_OUTLINE_REVERSE_FILL);
  LintOptions o = options;
  o.variable_font |= FT_HAS_MULTIPLE_MASTERS(font.face());
  if (!o.italic_font) o.italic_font = is_italic_font(font.face());
  // fontbakery's alignment zones: the baseline, the typographic ascender and descender, and from OS/2
  // version 2 on the cap height, and the x-height for glyphs named by one lower-case letter ("a", not "A"
  // or "a.sc").
  if (const auto* os2 = static_cast<const TT_OS2*>(FT_Get_Sfnt_Table(font.face(), FT_SFNT_OS2)); os2 && os2->version != 0xFFFF) {
    o.alignment_zones.push_back({"ascender", double(os2->sTypoAscender)});
    o.alignment_zones.push_back({"descender", double(os2->sTypoDescender)});
    if (os2->version >= 2) {
      const std::string name = font.glyph_name(glyph);
      if (name.size() == 1 && !std::isupper(static_cast<unsigned char>(name[0]))) o.alignment_zones.push_back({"x-height", double(os2->sxHeight)});
      o.alignment_zones.push_back({"cap height", double(os2->sCapHeight)});
    }
  }
  return lint_contours(contours_of(raw), outer_clockwise, font.metrics().units_per_em, o, glyph);
}

std::vector<LintResult> lint_font(const Font& font, const std::vector<unsigned>& glyphs, const LintOptions& options, int jobs,
                                  const std::function<void(std::size_t, std::size_t)>& progress) {
  std::vector<LintResult> results(glyphs.size());
  LintOptions o = options;  // the font's italic flag found once, not per glyph (it reads the name table)
  if (!o.italic_font) o.italic_font = is_italic_font(font.face());
  parallel_for_glyphs(
      font, glyphs.size(), jobs,
      [&](Font& local, std::size_t i) {
        try {
          results[i] = lint_glyph(local, glyphs[i], o);
        } catch (const Error& e) {
          results[i].issues.push_back({"load", "error", glyphs[i], -1, -1, {}, e.what()});
        }
      },
      progress);
  // fontbakery passes a font where alignment-miss, short-segment or colinear fires more than kFalsePositiveCutoff times:
  // so many are the font's style, not its mistakes. They stay listed, as information.
  std::map<std::string, int> fired;
  for (const LintResult& r : results)
    for (const LintIssue& i : r.issues) ++fired[i.check];
  for (LintResult& r : results)
    for (LintIssue& i : r.issues)
      if (kCutoffChecks.count(i.check) && fired[i.check] > kFalsePositiveCutoff) i.severity = "info";
  return results;
}

LintSummary summarize(const std::vector<LintResult>& results) {
  LintSummary s;
  for (const LintResult& r : results) {
    for (const LintIssue& issue : r.issues) {
      ++s.per_check[issue.check];
      (issue.severity == "error" ? s.errors : issue.severity == "warning" ? s.warnings : s.info)++;
    }
    s.joins_c0 += r.joins_c0;
    s.joins_g1 += r.joins_g1;
    s.joins_c1 += r.joins_c1;
  }
  return s;
}

void lint_report_json(JsonWriter& j, const Font& font, const std::vector<unsigned>& glyphs, const LintOptions& options,
                      const std::vector<LintResult>& results) {
  LintSummary s = summarize(results);
  j.begin_object().field("instance", font.instance_label()).field("font", font.name()).field("glyphs_checked", static_cast<std::int64_t>(glyphs.size()));
  j.field("errors", s.errors).field("warnings", s.warnings).field("info", s.info);
  j.key("joins").begin_object().field("C0", s.joins_c0).field("G1", s.joins_g1).field("C1", s.joins_c1).end_object();
  j.key("summary").begin_object();
  for (const std::string& check : kLintChecks)
    if (options.checks.count(check)) j.field(check, s.per_check[check]);
  j.end_object();
  j.key("issues").begin_array();
  for (const LintResult& r : results)
    for (const LintIssue& i : r.issues) {
      j.begin_object().field("glyph", i.glyph).field("name", font.glyph_name(i.glyph)).field("check", i.check);
      j.field("severity", i.severity).field("contour", i.contour).field("point", i.point);
      j.field("x", i.at.x).field("y", i.at.y).field("message", i.message).end_object();
    }
  j.end_array().end_object();
}

}  // namespace glyphscan
