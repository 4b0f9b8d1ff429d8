#pragma once
// Outline checks for font designers, each with a name, a severity and a place (glyph, contour, point,
// coordinates in font units). Geometry comes from the curve toolkit: continuity classes at joins
// (spline.hpp), intersection by subdivision (intersect.hpp), derivative roots for extrema (bezier.hpp).
//
// checks (severity):
//   direction (warning)          outer contours against the format's convention (TrueType clockwise, CFF and
//                                Type 1 counter-clockwise, y up), holes the other way (a contour crossing
//                                another is not its hole); mixed outer directions
//   kink (warning)               a join whose tangents differ by more than kink_min_deg but less than
//                                kink_max_deg: meant smooth, not quite, and enough to see
//   self-intersection (error)    a contour crossing itself; information in a variable font (by design there)
//   overlap (warning)            two contours crossing each other; information in a variable font
//   touching (warning)           a contour touching itself, or two contours touching, at a point where they do
//                                not cross (a vertex visited twice, curves tangent); information in a variable font
//   missing-extremum (warning)   a curve whose x or y extreme lies strictly inside it, with no point there
//   zero-length (warning)        a segment that starts and ends at one place (two on-curve points coincide)
//   duplicate-point (warning)    two consecutive off-curve points at the same coordinates
//   retracted-handle (info)      an off-curve point on its on-curve neighbour: harmless
//   tiny-contour (warning)       a contour enclosing almost nothing
//   short-contour (warning)      a contour of 2 points; of 1 point, information (TrueType anchors)
// and fontbakery's outline checks (Lib/fontbakery/checks/outline.py), each with its rule and threshold:
//   alignment-miss (warning)     an on-curve point within 2 units of the baseline, the typographic ascender or
//                                descender, the cap height, or (glyphs named by one lower-case letter) the
//                                x-height, but not on it (outline_alignment_miss)
//   short-segment (warning)      a curve, or a line after a line, shorter than 3 units or 0.6% of its contour's
//                                length (outline_short_segments)
//   colinear (warning)           two lines whose directions differ by less than 0.1 rad (5.7 degrees): a
//                                needless point (outline_colinear_vectors)
//   jaggy (warning)              two segments meeting at an angle of at most 0.25 rad (14 degrees): the outline
//                                turns back on itself (outline_jaggy_segments)
//   semi-vertical (warning)      a line within 0.5 degrees of vertical or horizontal but not on it; not run on
//                                italic fonts (outline_semi_vertical)
// fontbakery runs all but alignment-miss on static fonts only: in a variable font they are information here.
// As fontbakery passes a font where alignment-miss, short-segment or colinear fires more than 100 times (the
// font's style, not its mistakes), lint_font lists those as information then. docs/lint.md has each rule with
// its source and what the checks find on the test suite's fonts.
// Severities: error (the exit status is 1), warning, info.
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "glyphscan/font/font.hpp"
#include "glyphscan/tools/inspect.hpp"

namespace glyphscan {

inline const std::set<std::string> kLintChecks = {"direction",        "kink",           "self-intersection", "overlap",
                                                  "touching",         "missing-extremum", "zero-length",     "duplicate-point",
                                                  "retracted-handle", "tiny-contour",   "short-contour",     "alignment-miss",
                                                  "short-segment",    "colinear",       "jaggy",             "semi-vertical"};

// The subdivision work (pairs of pieces examined) the crossing tests of one glyph may take; past it they stop
// with a warning. Every glyph of DejaVu Sans, Cantarell, Inter and WenQuanYi stays below it.
inline constexpr long kMaxLintCrossingWork = long{1} << 22;
// A glyph of more contours than this is not linted (the overlap and direction checks compare every pair):
// one error says so. A composite that references one glyph twice at each level doubles with its depth
// (lint took 20 s and 2.2 GB for the 7.8 million warnings of such a font).
inline constexpr int kMaxLintContours = 4096;
// A glyph's issues past this many are not reported: the checks stop, and one warning says so.
inline constexpr std::size_t kMaxLintIssues = 10000;

// A height alignment-miss measures on-curve points against (font units, y up).
struct AlignmentZone {
  std::string name;  // "baseline", "x-height", ...
  double y = 0;
};

struct LintOptions {
  std::set<std::string> checks = kLintChecks;
  double kink_min_deg = 2;     // joins within this angle count as smooth (G1): integer coordinates wobble,
                               // and a designer sees a kink from about 2 degrees
  bool variable_font = false;  // crossings are information (lint_glyph sets it for variable fonts)
  // Italic: semi-vertical is not run. Unset, it is what fontbakery's is_italic says of the font (lint_font
  // asks once for all its glyphs).
  std::optional<bool> italic_font;
  std::vector<AlignmentZone> alignment_zones = {{"baseline", 0}};  // lint_glyph adds the font's
  double kink_max_deg = 10;    // beyond this a corner is meant
  double extremum_slack = 0.5;  // font units an extreme must pass the segment's ends by to count
  double tiny_area_per_em2 = 1e-6;  // of the em square's area
};

struct LintIssue {
  std::string check;
  std::string severity;  // "error", "warning" or "info"
  unsigned glyph = 0;
  int contour = -1;
  int point = -1;  // FreeType point index, when the issue is at a point
  Vec2 at;         // font units, y up
  std::string message;
};

struct LintResult {
  std::vector<LintIssue> issues;
  int joins_c0 = 0, joins_g1 = 0, joins_c1 = 0;  // continuity classes at on-curve joins (C1 includes C2)
  bool has_error() const;
};

// `outer_clockwise`: the convention of the format (true for TrueType).
LintResult lint_contours(const std::vector<ContourInfo>& contours, bool outer_clockwise, int units_per_em,
                         const LintOptions& options, unsigned glyph);
LintResult lint_glyph(Font& font, unsigned glyph, const LintOptions& options);
// fontbakery's is_italic: OS/2 fsSelection's or head macStyle's italic bit, "italic" in the full name, or a
// non-zero post italicAngle.
bool is_italic_font(FT_FaceRec_* face);
// Every glyph, in parallel; one result per glyph index.
std::vector<LintResult> lint_font(const Font& font, const std::vector<unsigned>& glyphs, const LintOptions& options, int jobs,
                                  const std::function<void(std::size_t, std::size_t)>& progress = {});

// The counts of a run: issues by severity and by check, and joins by continuity class.
struct LintSummary {
  int errors = 0, warnings = 0, info = 0;
  int joins_c0 = 0, joins_g1 = 0, joins_c1 = 0;
  std::map<std::string, int> per_check;
};
LintSummary summarize(const std::vector<LintResult>& results);

class JsonWriter;
// The JSON object `lint --json` writes for one instance: counts, joins, a summary per check, every issue.
void lint_report_json(JsonWriter& j, const Font& font, const std::vector<unsigned>& glyphs, const LintOptions& options,
                      const std::vector<LintResult>& results);

}  // namespace glyphscan
