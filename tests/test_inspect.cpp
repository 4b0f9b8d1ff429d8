// inspect (listing, JSON, drawing) and lint (each check fired by a small outline made for it).
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <string>

#include <algorithm>

#include "glyphscan/font/freetype.hpp"
#include "glyphscan/font/json.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/utf8.hpp"
#include "glyphscan/tools/inspect.hpp"
#include "glyphscan/tools/lint.hpp"
#include "test_support.hpp"

using namespace glyphscan;

TEST_SUITE_BEGIN("fast-inspect");

namespace doctest {
template <>
struct StringMaker<std::vector<std::string>> {  // the checks that fired, in failure messages
  static String convert(const std::vector<std::string>& names) {
    std::string out = "{";
    for (const std::string& n : names) out += (out.size() > 1 ? ", " : "") + n;
    return (out + "}").c_str();
  }
};
}  // namespace doctest

namespace {

using test::kConic;
using test::kCubic;
using test::kOn;
using Hand = test::HandOutline;

// The checks lint had before fontbakery's joined; the tests of each check's own outline use them alone.
LintOptions classic() {
  LintOptions o;
  o.checks = {"direction", "kink", "self-intersection", "overlap", "missing-extremum", "zero-length", "duplicate-point", "tiny-contour", "short-contour"};
  return o;
}

std::vector<std::string> checks_fired(Hand& h, LintOptions o = classic()) {
  const LintResult r = lint_contours(contours_of(h.ft), true, 1000, o, 0);
  std::vector<std::string> names;
  for (const LintIssue& i : r.issues) names.push_back(i.check);
  std::sort(names.begin(), names.end());
  return names;
}

using Names = std::vector<std::string>;

}  // namespace

TEST_CASE("signed areas of Bezier contours are exact") {
  Outline square;
  square.move_to({0, 0});
  square.line_to({10, 0});
  square.line_to({10, 10});
  square.line_to({0, 10});
  CHECK(signed_area(square.segments()) == doctest::Approx(100));  // counter-clockwise (y up)
  // The region under a parabola y = 4x(1-x) scaled: quad (0,0) (50,100) (100,0) and the chord: 2/3 * 100 * 50.
  Outline bump;
  bump.move_to({0, 0});
  bump.quad_to({50, 100}, {100, 0});
  CHECK(signed_area(bump.segments()) == doctest::Approx(-2.0 / 3 * 100 * 50));
  Outline cubic;
  cubic.move_to({0, 0});
  cubic.cubic_to({0, 100}, {100, 100}, {100, 0});  // 3/5 of width times control height, by the Bernstein integral
  CHECK(std::fabs(signed_area(cubic.segments())) == doctest::Approx(0.6 * 100 * 100));
}

TEST_CASE("inspect's segments are made of the raw points and the exact implied points, on every glyph") {
  // An implied on-curve point is the midpoint of two conic points: 847.5 when their sum is odd, never 847.
  Font font = Font::open(test::font_path(test::kDejaVu));
  int odd_midpoints = 0;
  for (int g = 0; g < font.num_glyphs(); ++g) {
    const std::vector<ContourInfo> contours = contours_of(font.load_unscaled(static_cast<unsigned>(g)));
    for (const ContourInfo& c : contours) {
      std::vector<Vec2> known(c.implied);
      for (const RawPoint& p : c.points) known.push_back({double(p.x), double(p.y)});
      for (const Vec2& q : c.implied) odd_midpoints += q.x != std::floor(q.x) || q.y != std::floor(q.y);
      for (const Segment& s : c.segments)
        for (int k = 0; k <= s.degree(); ++k)
          if (std::find(known.begin(), known.end(), s.p[k]) == known.end()) {
            FAIL_CHECK("glyph " << g << ": segment point (" << s.p[k].x << ", " << s.p[k].y << ") is neither a raw nor an implied point");
          }
    }
  }
  CHECK(odd_midpoints > 100);  // the font has plenty, so the test would see a truncation
}

TEST_CASE("inspect lists points with tags, implied points, segments and metrics") {
  Font font = Font::open(test::font_path(test::kDejaVu));
  const GlyphInfo g = inspect_glyph(font, font.glyph_index(U'o'), 32, Hinting::None, kDefaultTolerancePx);
  CHECK(g.name == "o");
  CHECK(g.unicode == U'o');
  CHECK(g.format == "TrueType");
  REQUIRE(g.contours.size() == 2);
  int conic = 0;
  for (const RawPoint& p : g.contours[0].points) conic += p.tag == "conic";
  CHECK(conic > 0);
  CHECK(!g.contours[0].implied.empty());
  CHECK(g.contours[0].polyline_vertices > static_cast<int>(g.contours[0].segments.size()));
  // Outer contour clockwise, hole counter-clockwise (TrueType), in font units.
  CHECK((g.contours[0].signed_area < 0) != (g.contours[1].signed_area < 0));
  CHECK(g.advance > 0);
  CHECK(g.advance_px == doctest::Approx(g.advance * 32 / g.units_per_em).epsilon(1e-6));
  // Pixel coordinates are the font units scaled, y flipped.
  const RawPoint& p = g.contours[0].points[0];
  CHECK(p.px.x == doctest::Approx(p.x * 32.0 / g.units_per_em).epsilon(0.02));
  CHECK(p.px.y == doctest::Approx(-p.y * 32.0 / g.units_per_em).epsilon(0.02));
  const std::string json = inspect_json(g);
  for (const char* key : {"\"contours\"", "\"points\"", "\"index\"", "\"x\"", "\"y\"", "\"tag\"", "\"conic\"", "\"segments\""})
    CHECK(json.find(key) != std::string::npos);
  CHECK(inspect_text(g).find("implied on-curve") != std::string::npos);
}

TEST_CASE("inspect handles cubic, composite and empty glyphs") {
  Font cff = Font::open(test::font_path(test::kCantarell));
  const GlyphInfo c = inspect_glyph(cff, cff.glyph_index(U'S'), 40, Hinting::None, kDefaultTolerancePx);
  bool cubic = false;
  for (const ContourInfo& ci : c.contours)
    for (const RawPoint& p : ci.points) cubic |= p.tag == "cubic";
  CHECK(cubic);
  Font tt = Font::open(test::font_path(test::kDejaVu));
  const GlyphInfo e_acute = inspect_glyph(tt, tt.glyph_index(U'\u00e9'), 40, Hinting::None, kDefaultTolerancePx);
  CHECK(e_acute.components.size() == 2);  // e + acute
  const GlyphInfo space = inspect_glyph(tt, tt.glyph_index(U' '), 40, Hinting::None, kDefaultTolerancePx);
  CHECK(space.contours.empty());
  CHECK(space.advance > 0);
  CHECK(inspect_text(space).find("no contours") != std::string::npos);
  const GlyphInfo hinted = inspect_glyph(tt, tt.glyph_index(U'H'), 12, Hinting::Normal, kDefaultTolerancePx);
  CHECK(hinted.hinted);
}

TEST_CASE("the drawing has every layer and renders") {
  Font font = Font::open(test::font_path(test::kDejaVu));
  const GlyphInfo g = inspect_glyph(font, font.glyph_index(U'g'), 20, Hinting::None, kDefaultTolerancePx);
  const Scene s = draw_glyph(font, g, kInspectLayers, 10);
  const std::string svg = s.svg();
  CHECK(svg.find("<path") != std::string::npos);    // fill
  CHECK(svg.find("<circle") != std::string::npos);  // points
  CHECK(svg.find(">12</text>") != std::string::npos);  // point numbers
  const RgbaImage png = s.render();
  CHECK(png.width() == s.width());
}

TEST_CASE("the drawing is as wide as its legend: nothing is cut on a narrow glyph") {
  Font font = Font::open(test::font_path(test::kCantarell));
  for (char32_t c : {U'i', U'a', U'l'}) {
    const GlyphInfo g = inspect_glyph(font, font.glyph_index(c), 64, Hinting::None, kDefaultTolerancePx);
    const Scene s = draw_glyph(font, g, kInspectLayers, 6);
    CHECK(s.width() >= label_width("on-curve point (filled), off-curve (hollow), implied on-curve (green)", 12) + 20);
  }
  CHECK(label_width("ii", 12) == doctest::Approx(2 * label_width("i", 12)));
  CHECK(label_width("W", 24) > label_width("i", 24));
}

TEST_CASE("clean outlines trigger no check") {
  Hand square({{{0, 0, kOn}, {0, 100, kOn}, {100, 100, kOn}, {100, 0, kOn}}});
  CHECK(checks_fired(square).empty());
  // A circle of four conics with points at the extremes, clockwise: smooth everywhere.
  Hand circle({{{50, 0, kOn}, {0, 0, kConic}, {0, 50, kOn}, {0, 100, kConic}, {50, 100, kOn}, {100, 100, kConic}, {100, 50, kOn}, {100, 0, kConic}}});
  CHECK(checks_fired(circle).empty());
  const LintResult r = lint_contours(contours_of(circle.ft), true, 1000, {}, 0);
  CHECK(r.joins_c1 == 4);
}

TEST_CASE("each bad outline triggers exactly its check") {
  Hand ccw({{{0, 0, kOn}, {100, 0, kOn}, {100, 100, kOn}, {0, 100, kOn}}});
  CHECK(checks_fired(ccw) == Names{"direction"});
  Hand kink({{{0, 0, kOn}, {0, 100, kOn}, {100, 100, kOn}, {150, 104, kConic}, {200, 109, kOn}, {200, 0, kOn}}});  // a line into a curve
  CHECK(checks_fired(kink) == Names{"kink"});
  Hand bowtie({{{0, 0, kOn}, {100, 100, kOn}, {100, 0, kOn}, {0, 100, kOn}}});
  CHECK(checks_fired(bowtie) == Names{"self-intersection"});
  Hand overlap({{{0, 0, kOn}, {0, 60, kOn}, {60, 60, kOn}, {60, 0, kOn}}, {{90, 80, kOn}, {90, 20, kOn}, {30, 20, kOn}, {30, 80, kOn}}});
  CHECK(checks_fired(overlap) == Names{"overlap"});
  Hand bump({{{0, 0, kOn}, {50, 100, kConic}, {100, 0, kOn}}});
  CHECK(checks_fired(bump) == Names{"missing-extremum"});
  Hand tiny({{{0, 0, kOn}, {0, 1, kOn}, {1, 0, kOn}}});
  CHECK(checks_fired(tiny) == Names{"tiny-contour"});
  Hand two({{{0, 0, kOn}, {10, 10, kOn}}});
  CHECK(checks_fired(two) == Names{"short-contour"});
  Hand dup({{{0, 0, kOn}, {0, 100, kOn}, {0, 100, kOn}, {100, 100, kOn}, {100, 0, kOn}}});
  CHECK(checks_fired(dup) == Names{"zero-length"});  // a repeated on-curve point: one finding, the zero-length line
  LintOptions only;
  only.checks = {"zero-length"};
  CHECK(checks_fired(dup, only) == Names{"zero-length"});
  LintOptions all_checks;
  // An off-curve point on its on-curve neighbour is a retracted handle (information); two off-curve points
  // at one place are a duplicate; a curve whose points all coincide is one zero-length finding.
  Hand retracted({{{0, 0, kOn}, {0, 100, kOn}, {0, 100, kCubic}, {50, 100, kCubic}, {100, 100, kOn}, {100, 0, kOn}}});
  CHECK(checks_fired(retracted, all_checks) == Names{"retracted-handle"});
  CHECK(lint_contours(contours_of(retracted.ft), true, 1000, {}, 0).issues.at(0).severity == "info");
  Hand twin({{{0, 0, kOn}, {0, 100, kOn}, {50, 100, kCubic}, {50, 100, kCubic}, {100, 100, kOn}, {100, 0, kOn}}});
  CHECK(checks_fired(twin, all_checks) == Names{"duplicate-point"});
  Hand collapsed({{{0, 0, kOn}, {0, 100, kOn}, {0, 100, kCubic}, {0, 100, kCubic}, {0, 100, kOn}, {100, 100, kOn}, {100, 0, kOn}}});
  CHECK(checks_fired(collapsed, all_checks) == Names{"zero-length"});
  const LintResult severe = lint_contours(contours_of(bowtie.ft), true, 1000, {}, 0);
  CHECK(severe.has_error());
  CHECK(severe.issues[0].severity == "error");
  CHECK(!lint_contours(contours_of(kink.ft), true, 1000, {}, 0).has_error());
}

TEST_CASE("lint tells touching from crossing: a vertex visited twice, contours sharing a corner, a figure eight" * doctest::test_suite("fast-threads")) {
  LintOptions crossings;
  crossings.checks = {"self-intersection", "overlap", "touching"};
  // Two squares of one contour meeting at the corner (50, 50): the contour touches itself there.
  Hand corners({{{0, 0, kOn}, {0, 50, kOn}, {50, 50, kOn}, {50, 100, kOn}, {100, 100, kOn}, {100, 50, kOn}, {50, 50, kOn}, {50, 0, kOn}}});
  CHECK(checks_fired(corners, crossings) == Names{"touching"});
  const LintResult touch = lint_contours(contours_of(corners.ft), true, 1000, crossings, 0);
  CHECK(!touch.has_error());
  CHECK(touch.issues.at(0).at == Vec2{50, 50});
  // Through the same vertex, crossing over: a figure eight.
  Hand eight({{{0, 0, kOn}, {50, 50, kOn}, {100, 100, kOn}, {100, 0, kOn}, {50, 50, kOn}, {0, 100, kOn}}});
  CHECK(checks_fired(eight, crossings) == Names{"self-intersection"});
  // Crossing inside two lines (a bow tie): a crossing, not a touch.
  Hand bowtie({{{0, 0, kOn}, {100, 100, kOn}, {100, 0, kOn}, {0, 100, kOn}}});
  CHECK(checks_fired(bowtie, crossings) == Names{"self-intersection"});
  // Two contours sharing a corner touch; two sharing part of an edge touch; two crossing overlap.
  Hand shared({{{0, 0, kOn}, {0, 50, kOn}, {50, 50, kOn}, {50, 0, kOn}}, {{50, 50, kOn}, {50, 100, kOn}, {100, 100, kOn}, {100, 50, kOn}}});
  CHECK(checks_fired(shared, crossings) == Names{"touching"});
  Hand abutting({{{0, 0, kOn}, {0, 50, kOn}, {50, 50, kOn}, {50, 0, kOn}}, {{50, 10, kOn}, {50, 40, kOn}, {90, 40, kOn}, {90, 10, kOn}}});
  CHECK(checks_fired(abutting, crossings) == Names{"touching"});
  Hand crossing({{{0, 0, kOn}, {0, 60, kOn}, {60, 60, kOn}, {60, 0, kOn}}, {{30, 20, kOn}, {30, 80, kOn}, {90, 80, kOn}, {90, 20, kOn}}});
  CHECK(checks_fired(crossing, crossings) == Names{"overlap"});
}

TEST_CASE("lint of the shade glyph of URW's Nimbus Sans, a checkerboard of one contour touching itself: no error" * doctest::test_suite("fast-threads")) {
  const char* path = "/usr/share/fonts/opentype/urw-base35/NimbusSans-Regular.otf";  // Debian's fonts-urw-base35
  Font font = Font::open(path);
  const LintResult r = lint_glyph(font, font.glyph_index(U'\u2592'), {});
  CHECK(!r.has_error());
  bool touching = false;
  for (const LintIssue& i : r.issues) touching |= i.check == "touching" && i.at == Vec2{164, 583};
  CHECK(touching);
}

TEST_CASE("lint's severities: single points are information, crossings are information in variable fonts, small kinks are smooth" * doctest::test_suite("fast-threads")) {
  auto severity_of = [](Hand& h, const LintOptions& o = classic()) {
    const LintResult r = lint_contours(contours_of(h.ft), true, 1000, o, 0);
    REQUIRE(r.issues.size() == 1);
    return r.issues[0].severity;
  };
  Hand point({{{0, 0, kOn}, {0, 100, kOn}, {100, 100, kOn}, {100, 0, kOn}}, {{300, 300, kOn}}});  // a square and an anchor
  CHECK(severity_of(point) == "info");
  CHECK(!lint_contours(contours_of(point.ft), true, 1000, {}, 0).has_error());
  Hand two({{{0, 0, kOn}, {10, 10, kOn}}});
  CHECK(severity_of(two) == "warning");
  LintOptions variable = classic();
  variable.variable_font = true;
  Hand bowtie({{{0, 0, kOn}, {100, 100, kOn}, {100, 0, kOn}, {0, 100, kOn}}});
  CHECK(severity_of(bowtie) == "error");
  CHECK(severity_of(bowtie, variable) == "info");
  // Two clockwise squares, the second's test point inside the first: crossing contours do not nest, so
  // neither is taken for a hole running the wrong way; only the overlap is reported.
  Hand crossing({{{0, 0, kOn}, {0, 60, kOn}, {60, 60, kOn}, {60, 0, kOn}}, {{30, 20, kOn}, {30, 80, kOn}, {90, 80, kOn}, {90, 20, kOn}}});
  CHECK(checks_fired(crossing) == Names{"overlap"});
  CHECK(severity_of(crossing) == "warning");
  CHECK(severity_of(crossing, variable) == "info");
  // A line into a curve turning by 0.92 degrees (8 units in 500) is smooth by default (kink_min_deg 2), a
  // kink with a smaller threshold.
  Hand slight({{{0, 0, kOn}, {0, 1000, kOn}, {1000, 1000, kOn}, {1500, 1008, kConic}, {2000, 1017, kOn}, {2000, 0, kOn}}});
  CHECK(checks_fired(slight).empty());
  LintOptions fine = classic();
  fine.kink_min_deg = 0.5;
  CHECK(checks_fired(slight, fine) == Names{"kink"});
}

TEST_CASE("fontbakery's outline checks: each fires on its own outline with fontbakery's thresholds, none on a clean square") {
  auto fires = [](Hand& h, const char* check) {
    LintOptions o;
    o.checks = {check};
    return !lint_contours(contours_of(h.ft), true, 1000, o, 0).issues.empty();
  };
  Hand square({{{0, 0, kOn}, {0, 100, kOn}, {100, 100, kOn}, {100, 0, kOn}}});
  for (const char* check : {"alignment-miss", "short-segment", "colinear", "jaggy", "semi-vertical"}) CHECK_MESSAGE(!fires(square, check), check);
  Hand lifted({{{0, 2, kOn}, {0, 100, kOn}, {100, 100, kOn}, {100, 2, kOn}}});  // 2 units off the baseline
  CHECK(fires(lifted, "alignment-miss"));
  Hand lifted3({{{0, 3, kOn}, {0, 100, kOn}, {100, 100, kOn}, {100, 3, kOn}}});  // 3 units: meant
  CHECK(!fires(lifted3, "alignment-miss"));
  Hand stub({{{0, 0, kOn}, {0, 100, kOn}, {100, 100, kOn}, {102, 98, kOn}, {102, 0, kOn}}});  // a 2.8-unit line after a line
  CHECK(fires(stub, "short-segment"));
  Hand bend({{{0, 0, kOn}, {0, 50, kOn}, {2, 100, kOn}, {100, 100, kOn}, {100, 0, kOn}}});  // 2.3 degrees at (0, 50)
  CHECK(fires(bend, "colinear"));
  Hand spike({{{0, 0, kOn}, {100, 0, kOn}, {0, 10, kOn}}});  // 5.7 degrees at (100, 0)
  CHECK(fires(spike, "jaggy"));
  Hand lean({{{0, 0, kOn}, {1, 200, kOn}, {100, 200, kOn}, {100, 0, kOn}}});  // 0.29 degrees off vertical
  CHECK(fires(lean, "semi-vertical"));
  Hand slant({{{0, 0, kOn}, {1, 100, kOn}, {100, 100, kOn}, {100, 0, kOn}}});  // 0.57 degrees: past fontbakery's 0.5
  CHECK(!fires(slant, "semi-vertical"));
  LintOptions variable;
  variable.checks = {"semi-vertical"};
  variable.variable_font = true;
  CHECK(lint_contours(contours_of(lean.ft), true, 1000, variable, 0).issues.at(0).severity == "info");
  LintOptions italic;
  italic.checks = {"semi-vertical"};
  italic.italic_font = true;  // fontbakery does not run it on italic fonts
  CHECK(lint_contours(contours_of(lean.ft), true, 1000, italic, 0).issues.empty());
  // short-segment measures against the segment's own contour: a 20-unit line is short beside a contour of
  // 4000 units (0.6% = 24), not because another contour of the glyph is long.
  Hand notch({{{0, 0, kOn}, {0, 1000, kOn}, {990, 1000, kOn}, {1000, 980, kOn}, {1000, 0, kOn}}, {{2000, 0, kOn}, {2000, 100, kOn}, {2100, 100, kOn}, {2100, 0, kOn}}});
  LintOptions short_only;
  short_only.checks = {"short-segment"};
  const LintResult shorts = lint_contours(contours_of(notch.ft), true, 1000, short_only, 0);
  REQUIRE(shorts.issues.size() == 1);  // the 22.4-unit line; the square's 100-unit sides are over its 3 units
  CHECK(shorts.issues[0].contour == 0);
  CHECK(shorts.issues[0].message == "line of 22.4 units, under 24 units (3 units, or 0.6% of its contour's 3992.4 units)");
}

TEST_CASE("lint over both bundled fonts" * doctest::test_suite("fast-threads")) {
  for (const char* file : {test::kDejaVu, test::kCantarell}) {
    Font font = Font::open(test::font_path(file));
    std::vector<unsigned> glyphs;
    for (int g = 0; g < font.num_glyphs(); g += file == test::kDejaVu ? 5 : 1) glyphs.push_back(static_cast<unsigned>(g));
    const auto results = lint_font(font, glyphs, {}, 2);
    CHECK(results.size() == glyphs.size());
    int issues = 0;
    for (const LintResult& r : results) issues += static_cast<int>(r.issues.size());
    MESSAGE(file << ": " << issues << " issues");
    if (file == test::kDejaVu) {  // over 100 short segments (its many small quadratics): information, as fontbakery passes them
      int short_segments = 0;
      for (const LintResult& r : results)
        for (const LintIssue& i : r.issues)
          if (i.check == "short-segment") {
            ++short_segments;
            CHECK(i.severity == "info");
          }
      CHECK(short_segments > 100);
    }
    CHECK(issues > 0);  // both fonts have a few nearly smooth joins
  }
}

TEST_CASE("numbers in JSON and listings are exact: the shortest text that reads back the same, and never -0") {
  CHECK(exact_number(431590.5) == "431590.5");
  CHECK(exact_number(7.265625) == "7.265625");
  CHECK(exact_number(-1120.125) == "-1120.125");
  CHECK(exact_number(-0.0) == "0");
  CHECK(exact_number(0.1) == "0.1");
  CHECK(exact_number(0.0002) == "0.0002");  // fixed where %g would be, not 2e-04
  CHECK(exact_number(1e-5) == "1e-05");
  CHECK(exact_number(1e20) == "1e+20");
  std::mt19937_64 rng(5);
  for (int i = 0; i < 2000; ++i) {
    const double v = std::ldexp(static_cast<double>(rng() >> 11) - 4e15, static_cast<int>(rng() % 80) - 60);
    CHECK(std::stod(exact_number(v)) == v);
  }
  JsonWriter j;
  j.begin_array().value(847.5).value(-0.0).end_array();
  CHECK(j.str().find("847.5") != std::string::npos);
  CHECK(j.str().find("-0") == std::string::npos);
}

TEST_CASE("lint's crossing tests end in bounded work: a contour folded 300 times along one line, 200 nested lenses" * doctest::test_suite("fast-threads")) {
  const std::string corpus = std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/fuzz/corpus/font/";
  Font folded = Font::open(corpus + "cff-folded-along-one-line.otf");
  const LintResult f = lint_glyph(folded, folded.glyph_index('A'), {});
  CHECK(f.has_error());  // the contour retraces itself: collinear lines meet along their overlap
  Font lenses = Font::open(corpus + "nested-lenses.ttf");
  const LintResult l = lint_glyph(lenses, lenses.glyph_index('A'), {});
  const bool stopped = std::any_of(l.issues.begin(), l.issues.end(), [](const LintIssue& i) {
    return i.severity == "warning" && i.message.find("crossing tests stopped after") != std::string::npos;
  });
  CHECK(stopped);  // curves close together everywhere: the glyph's budget ends the tests, with a warning
}

TEST_CASE("json_escape: valid UTF-8 JSON for any bytes, as post and CFF glyph names are raw bytes (#33)") {
  CHECK(json_escape("caf\xc3\xa9 \"q\" \\") == "\"caf\xc3\xa9 \\\"q\\\" \\\\\"");  // valid UTF-8 kept
  CHECK(json_escape("a\x1b[2J") == "\"a\\u001b[2J\"");
  CHECK(json_escape("\xff\xc0\x80z") == "\"\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbdz\"");  // each invalid byte here one U+FFFD
  std::mt19937 rng(13);
  for (int trial = 0; trial < 2000; ++trial) {
    std::string bytes(rng() % 12, '\0');
    for (char& b : bytes) b = static_cast<char>(rng());
    const std::string json = json_escape(bytes);
    REQUIRE(decode_utf8(json).invalid_count == 0);
    for (unsigned char c : json) REQUIRE(c >= 0x20);
  }
}

TEST_CASE("lint on one contour of 30,000 points: each issue names the nearest point, found without a scan per issue (#33)" * doctest::test_suite("fast-threads")) {
  Font font = Font::open(std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/fuzz/corpus/font/contour-30000-points.ttf");
  const LintResult r = lint_glyph(font, font.glyph_index(U'A'), {});
  REQUIRE(r.issues.size() > 1000);  // 9 s before, for its 60,000 reports
  std::vector<ContourInfo> contours = contours_of(font.load_unscaled(font.glyph_index(U'A')));
  REQUIRE(contours.size() == 1);
  // The point each issue names is the first of the nearest (the scan it replaced), on a sample.
  for (std::size_t i = 0; i < r.issues.size(); i += 997) {
    const LintIssue& issue = r.issues[i];
    if (issue.point < 0 || issue.check == "duplicate-point" || issue.check == "retracted-handle" || issue.check == "short-contour")
      continue;  // these name their own point
    int best = -1;
    double d = 1e300;
    for (const RawPoint& p : contours[0].points)
      if (const double e = std::hypot(p.x - issue.at.x, p.y - issue.at.y); e < d) d = e, best = p.index;
    CHECK(issue.point == best);
  }
}

TEST_CASE("lint on a composite that doubles at each level: past the size limits one error, and at most kMaxLintIssues (#33)" * doctest::test_suite("fast-threads")) {
  Font font = Font::open(std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/fuzz/corpus/font/composite-growth.ttf");
  // Glyph order: .notdef, g0 .. g20, A. Level 13 is 8192 triangles, past kMaxLintContours; from level 14 on,
  // 49152 points and more, FreeType refuses to load them (lint of the font: 16 s and 2.2 GB before).
  const LintResult big = lint_glyph(font, 14, {});
  REQUIRE(big.issues.size() == 1);
  CHECK(big.issues[0].check == "too-large");
  CHECK_THROWS_AS(lint_glyph(font, 15, {}), Error);
  // Level 12: 4096 triangles, at the contour limit, overlapping in millions of pairs: the issues stop at the cap.
  const LintResult level12 = lint_glyph(font, 13, {});
  CHECK(level12.issues.size() == kMaxLintIssues + 1);
  CHECK(level12.issues.back().check == "too-many-issues");
}

TEST_SUITE_END();
