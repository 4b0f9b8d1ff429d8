// Overlapping contours: the classification, exact values where accumulation would count overlaps twice,
// and every glyph of a variable font against Clipper's union filled by accumulation.
#include <doctest/doctest.h>

#include <chrono>
#include <numbers>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include "glyphscan/font/font.hpp"
#include "glyphscan/font/freetype.hpp"
#include "glyphscan/raster/overlap.hpp"
#include "glyphscan/raster/raster.hpp"
#include "glyphscan/tools/compare.hpp"
#include "reference.hpp"
#include "test_support.hpp"

using namespace glyphscan;

TEST_SUITE_BEGIN("fast-raster");
using namespace glyphscan::test;  // the filler tests' helpers: box, polygons, filled, ink, level

namespace {


// Each pixel rounds to the nearest level: at most half a level each.
bool close_to(double got, double area, int pixels) { return std::fabs(got - area) <= pixels * 0.5 / 255 + 1e-9; }

}  // namespace

TEST_CASE("classify_overlap: holes and separate contours are None; meeting, nesting the same way and crossing are not") {
  CHECK(classify_overlap(polygons({box(0, 0, 10, 10), box(3, 3, 7, 7, true)})) == Overlap::None);   // a hole
  CHECK(classify_overlap(polygons({box(0, 0, 4, 4), box(6, 0, 9, 4)})) == Overlap::None);           // apart
  CHECK(classify_overlap(polygons({box(0, 0, 10, 10), box(3, 3, 7, 7)})) == Overlap::BetweenContours);  // nested, same way
  CHECK(classify_overlap(polygons({box(0, 0, 6, 6), box(3, 3, 9, 9)})) == Overlap::BetweenContours);    // crossing
  CHECK(classify_overlap(polygons({box(0, 0, 3, 3), box(3, 0, 6, 3)})) == Overlap::BetweenContours);    // a shared edge
  CHECK(classify_overlap(polygons({box(0, 0, 4, 4), box(6, 0, 9, 4, true)})) == Overlap::BetweenContours);  // +1 and -1
  CHECK(classify_overlap(polygons({{{0, 0}, {10, 10}, {10, 0}, {0, 10}}})) == Overlap::Present);        // a bow-tie
}

TEST_CASE("classify_overlap: chains meeting only at the vertex they share, at a top and at a bottom, with flat runs there") {
  // A triangle, a box (its flat top and bottom belong to the chains before the turn), a diamond.
  CHECK(classify_overlap(polygons({{{5, 0}, {9, 8}, {1, 8}}})) == Overlap::None);
  CHECK(classify_overlap(polygons({box(0, 0, 4, 4)})) == Overlap::None);
  CHECK(classify_overlap(polygons({{{5, 0}, {9, 4}, {5, 8}, {1, 4}}})) == Overlap::None);
  // A spike: the walk turns back along the edge it came by (the chains meet beyond the shared vertex).
  CHECK(classify_overlap(polygons({{{0, 0}, {4, 0}, {4, 4}, {4, 2}, {4, 6}, {0, 6}}})) == Overlap::Present);
  // A polygon touching itself at a vertex it visits twice (a figure eight): Present.
  CHECK(classify_overlap(polygons({{{0, 0}, {4, 4}, {8, 0}, {8, 8}, {4, 4}, {0, 8}}})) == Overlap::Present);
  // A vertex of one contour on an edge of another: they meet.
  CHECK(classify_overlap(polygons({box(0, 0, 4, 4), {{4, 2}, {8, 0}, {8, 4}}})) == Overlap::BetweenContours);
  // Apart by 1e-6 px along a horizontal line: apart; by 1e-8: touching.
  CHECK(classify_overlap(polygons({box(0, 0, 4, 4), box(4 + 1e-6, 1, 8, 3)})) == Overlap::None);
  CHECK(classify_overlap(polygons({box(0, 0, 4, 4), box(4 + 1e-8, 1, 8, 3)})) == Overlap::BetweenContours);
  // A flat run of one contour across another's edge at the height of its vertices: a crossing.
  CHECK(classify_overlap(polygons({{{0, 0}, {2, 0}, {2, 2}, {6, 2}, {6, 4}, {0, 4}}, box(3, 1, 5, 3, true)})) == Overlap::BetweenContours);
  // Contours of nothing but flat edges bound nothing: left out.
  CHECK(classify_overlap(polygons({box(0, 0, 4, 4), {{1, 2}, {3, 2}, {2, 2}}})) == Overlap::None);
  CHECK(classify_overlap(Polygons{}) == Overlap::None);
}

namespace {

// Random sets in general position, where the chains and the edge-pair sweep must answer alike: random
// polygons (self-intersecting in general), and rings of regular polygons around random centres, nested or
// apart, in random directions (None whenever the directions alternate and nothing crosses).
Polygons general_position_set(std::mt19937& rng, int trial) {
  std::uniform_real_distribution<double> u(0, 40), radius(0.5, 12), turn(0, 2 * std::numbers::pi);
  Polygons p;
  if (trial % 2 == 0) {
    for (int k = 0, n = 1 + trial % 3; k < n; ++k) {
      for (int v = 0; v < 3 + trial % 11; ++v) p.points.push_back({u(rng), u(rng)});
      p.ends.push_back(static_cast<std::uint32_t>(p.points.size()));
    }
    return p;
  }
  const Vec2 centre{u(rng), u(rng)};
  for (int k = 0, n = 1 + trial % 4; k < n; ++k) {
    const Vec2 c = k % 2 ? centre + Vec2{radius(rng) * 0.2, radius(rng) * 0.2} : Vec2{u(rng), u(rng)};
    const double r = radius(rng), phase = turn(rng);
    const int sides = 3 + static_cast<int>(rng() % 30);
    const bool reversed = rng() % 2;
    for (int v = 0; v < sides; ++v) {
      const double a = phase + (reversed ? -1 : 1) * 2 * std::numbers::pi * v / sides;
      p.points.push_back(c + Vec2{r * std::cos(a), r * std::sin(a)});
    }
    p.ends.push_back(static_cast<std::uint32_t>(p.points.size()));
  }
  return p;
}

}  // namespace

TEST_CASE("differential: the chains answer as the edge-pair sweep (their twin) on random sets and every glyph of both bundled fonts") {
  std::mt19937 rng(314);
  int answers[4] = {};
  for (int trial = 0; trial < 4000; ++trial) {
    const Polygons p = general_position_set(rng, trial);
    const Overlap got = classify_overlap(p);
    ++answers[static_cast<int>(got)];
    REQUIRE(got == reference::classify_overlap(p));
  }
  MESSAGE("random sets: None " << answers[1] << ", BetweenContours " << answers[2] << ", Present " << answers[3]);
  CHECK(answers[1] > 400);  // every answer is reached often
  CHECK(answers[2] > 400);
  CHECK(answers[3] > 400);
  OverlapClassifier classifier;  // one classifier for every glyph: its scratch kept between outlines
  for (const char* file : {kDejaVu, kCantarell}) {
    Font font = Font::open(font_path(file));
    Outline outline;
    Polygons polys;
    for (double px : {8.0, 16.0, 64.0}) {
      font.set_pixel_size(px);
      int differ = 0, overlapping = 0;
      for (int g = 0; g < font.num_glyphs(); ++g) {
        const FT_Outline& ft = font.load_outline(static_cast<unsigned>(g));
        if (ft.n_points == 0) continue;
        convert_outline(ft, fit_canvas(ft, 0), outline);
        flatten(outline, Flattening{}, polys);
        const Overlap got = classifier.classify(polys);
        overlapping += got != Overlap::None;
        differ += got != reference::classify_overlap(polys);
      }
      const std::string name = file;
      CAPTURE(name);
      CAPTURE(px);
      CHECK(differ == 0);
      if (name == kDejaVu) CHECK(overlapping > 80);  // composites such as U+01EC (Cantarell has none)
    }
  }
}

TEST_CASE("degenerate sets on a half-pixel grid (touching, shared edges and vertices, spikes, flat runs): whatever the chains answer, the fill is the union's area") {
  // On a grid, contours touch and run along each other, walks fold back on their own edges, and flat
  // runs double back: the cases where a classification could call overlapping contours None.
  std::mt19937 rng(2718);
  std::uniform_int_distribution<int> coord(0, 20), count(1, 3), nvert(3, 9);
  Rasterizer raster;
  int worst = 0, answers[4] = {};
  for (int trial = 0; trial < 1500; ++trial) {
    Polygons p;
    for (int k = count(rng); k > 0; --k) {
      if (trial % 3 == 0) {  // boxes: apart, touching, nested, in either direction
        const double x0 = coord(rng) / 2.0, y0 = coord(rng) / 2.0;
        const auto b = box(x0, y0, x0 + 0.5 + coord(rng) / 4.0, y0 + 0.5 + coord(rng) / 4.0, rng() % 2);
        p.points.insert(p.points.end(), b.begin(), b.end());
      } else {
        for (int v = nvert(rng); v > 0; --v) p.points.push_back({coord(rng) / 2.0, coord(rng) / 2.0});
      }
      p.ends.push_back(static_cast<std::uint32_t>(p.points.size()));
    }
    ++answers[static_cast<int>(classify_overlap(p))];
    for (FillRule rule : {FillRule::NonZero, FillRule::EvenOdd}) {
      GrayImage img(11, 11);
      raster.fill(p, rule, img);
      worst = std::max(worst, reference::worst_level_difference(img, reference::filled_region(p, rule), FillRule::NonZero));
    }
  }
  MESSAGE("None " << answers[1] << ", BetweenContours " << answers[2] << ", Present " << answers[3] << "; worst " << worst << " levels");
  CHECK(answers[1] > 150);
  CHECK(worst <= 1);
}

TEST_CASE("two overlapping squares give their union's area, pixel by pixel") {
  // [0.5, 6.5]^2 and [3.25, 9.25]^2 overlap in 3.25 x 3.25; accumulation would count that twice where
  // the overlap's edges cut pixels, under either rule.
  const Polygons same = polygons({box(0.5, 0.5, 6.5, 6.5), box(3.25, 3.25, 9.25, 9.25)});
  const GrayImage nz = filled(same, FillRule::NonZero, 10, 10);
  CHECK(close_to(ink(nz), 72 - 3.25 * 3.25, 100));
  CHECK(nz.at(3, 3) == 255);               // inside both
  CHECK(nz.at(6, 4) == level(1.0));        // the first square's right edge at 6.5 runs inside the second
  CHECK(nz.at(6, 9) == level(0.25));       // the second's corner pixel: 1 x 0.25
  CHECK(nz.at(6, 0) == level(0.5 * 0.5));  // the first's corner
  const GrayImage accumulated = filled(same, FillRule::NonZero, 10, 10, Overlap::None);
  CHECK(accumulated.at(6, 4) == 255);  // (the classical result is the same here: both clamp) ...
  CHECK(accumulated.at(3, 6) == level(1.0));
  // ... but where an edge of one crosses a pixel the other covers in part, only the union is right.
  const Polygons shifted = polygons({box(0.5, 0.5, 6.3, 6.5), box(6.1, 3.25, 9.25, 9.25)});
  const GrayImage exact = filled(shifted, FillRule::NonZero, 10, 10), twice = filled(shifted, FillRule::NonZero, 10, 10, Overlap::None);
  CHECK(exact.at(6, 4) == 255);  // x 6 .. 6.3 from the first and 6.1 .. 7 from the second: all of it
  // In the row above, the second covers y 3.25 .. 4 only: 0.3 + 0.75 x 0.9 less the 0.2 x 0.75 both cover.
  CHECK(exact.at(6, 3) == level(0.3 + 0.75 * 0.9 - 0.75 * 0.2));
  CHECK(twice.at(6, 3) == level(std::min(1.0, 0.3 + 0.75 * 0.9)));
  // Even-odd: the overlap is a hole.
  const GrayImage eo = filled(same, FillRule::EvenOdd, 10, 10);
  CHECK(close_to(ink(eo), 72 - 2 * 3.25 * 3.25, 100));
  CHECK(eo.at(4, 4) == 0);
}

TEST_CASE("opposite directions cancel under non-zero: a +1 and a -1 square sharing a pixel") {
  // Accumulation cancels the two within the shared pixels; their union under non-zero covers both.
  const Polygons p = polygons({box(0.5, 0.5, 4.5, 4.5), box(4.5, 0.5, 8.5, 4.5, true)});
  const GrayImage exact = filled(p, FillRule::NonZero, 9, 5);
  CHECK(close_to(ink(exact), 32, 45));
  CHECK(exact.at(4, 2) == 255);
  CHECK(filled(p, FillRule::NonZero, 9, 5, Overlap::None).at(4, 2) == 0);
}

TEST_CASE("a sliver 0.01 px wide over a square changes nothing; one outside adds its own area") {
  const Vec2 a{1.3, 1.7}, b{3.9, 4.1};
  const Vec2 off{-0.01 * (b.y - a.y) / std::hypot(b.x - a.x, b.y - a.y), 0.01 * (b.x - a.x) / std::hypot(b.x - a.x, b.y - a.y)};
  const std::vector<Vec2> sliver = {a, b, b + off, a + off};
  const GrayImage covered = filled(polygons({box(1, 1, 5, 5), sliver}), FillRule::NonZero, 6, 6);
  for (int y = 1; y < 5; ++y)
    for (int x = 1; x < 5; ++x) CHECK(covered.at(x, y) == 255);
  const GrayImage beside = filled(polygons({box(4.5, 0, 6, 6), sliver}), FillRule::NonZero, 6, 6);
  CHECK(close_to(ink(beside), 1.5 * 6 + 0.01 * std::hypot(b.x - a.x, b.y - a.y), 36));
}

TEST_CASE("coincident edges: an identical copy of a contour adds nothing, a shared edge leaves no seam") {
  const GrayImage once = filled(polygons({box(0.3, 0.3, 4.7, 4.7)}), FillRule::NonZero, 5, 5);
  const GrayImage twice = filled(polygons({box(0.3, 0.3, 4.7, 4.7), box(0.3, 0.3, 4.7, 4.7)}), FillRule::NonZero, 5, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x) CHECK(std::abs(once.at(x, y) - twice.at(x, y)) <= 1);
  CHECK(once.at(0, 2) == level(0.7));
  const GrayImage seam = filled(polygons({box(0.5, 0.5, 3.3, 3.5), box(3.3, 0.5, 6.5, 3.5)}), FillRule::NonZero, 7, 4);
  CHECK(seam.at(3, 1) == 255);
  CHECK(seam.at(3, 0) == level(0.5));
  // Three squares over one pixel: still the union.
  const GrayImage three = filled(polygons({box(0.2, 0.2, 1.8, 1.8), box(0.6, 0.4, 2, 2), box(0.4, 0.6, 2, 2)}), FillRule::NonZero, 2, 2);
  CHECK(three.at(0, 0) == level(0.8 * 0.8));
  CHECK(three.at(1, 1) == 255);
}

TEST_CASE("differential: the exact sweep matches accumulation, its twin, wherever accumulation is exact (random simple sets, glyphs without overlaps)") {
  // Accumulation is the exact area where the winding is 0 or one sign's 1: a simple polygon, with a hole
  // of the other direction inside it. Both forced through the sweep must agree with it within a level.
  Rasterizer raster;
  int worst = 0, compared = 0;
  auto compare = [&](const Polygons& p, FillRule rule, int w, int h) {
    GrayImage swept(w, h), accumulated(w, h);
    raster.fill(p, rule, swept, Overlap::Present);
    raster.fill(p, rule, accumulated, Overlap::None);
    for (std::size_t i = 0; i < swept.pixels().size(); ++i) worst = std::max(worst, std::abs(swept.pixels()[i] - accumulated.pixels()[i]));
    ++compared;
  };
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> centre(2, 22), radius(0.05, 14), turn(0, 2 * std::numbers::pi);
  // A star-shaped polygon around c, radii scaled by `scale`: simple, its direction that of `sense`.
  auto star = [&](Vec2 c, const std::vector<double>& angles, const std::vector<double>& radii, double scale, int sense) {
    std::vector<Vec2> poly;
    for (std::size_t k = 0; k < angles.size(); ++k) {
      const double a = sense * angles[k];
      poly.push_back({c.x + scale * radii[k] * std::cos(a), c.y + scale * radii[k] * std::sin(a)});
    }
    return poly;
  };
  for (int trial = 0; trial < 600; ++trial) {
    const int n = 3 + trial % 23;
    std::vector<double> angles(n), radii(n);
    for (double& a : angles) a = turn(rng);
    std::sort(angles.begin(), angles.end());
    for (double& r : radii) r = radius(rng);
    const Vec2 c{centre(rng), centre(rng)};
    const int sense = trial % 2 ? 1 : -1;
    const Polygons set = trial % 3 == 0 ? polygons({star(c, angles, radii, 1, sense), star(c, angles, radii, 0.5, -sense)})  // a hole
                                        : polygons({star(c, angles, radii, 1, sense)});
    if (classify_overlap(set) != Overlap::None) continue;  // a hole may leave a star whose centre is outside it
    for (FillRule rule : {FillRule::NonZero, FillRule::EvenOdd}) compare(set, rule, 24, 24);
  }
  Font font = Font::open(std::string(GLYPHSCAN_SOURCE_DIR) + "/fonts/DejaVuSans.ttf");
  Outline outline;
  Polygons polys;
  for (double px : {8.0, 40.0}) {
    font.set_pixel_size(px);
    for (int g = 0; g < font.num_glyphs(); g += 5) {
      FT_Outline& ft = font.load_outline(static_cast<unsigned>(g));
      if (ft.n_points == 0) continue;
      const Placement place = fit_canvas(ft, 1);
      convert_outline(ft, place, outline);
      flatten(outline, Flattening{}, polys);
      if (classify_overlap(polys) == Overlap::None) compare(polys, outline.fill_rule, place.width, place.height);
    }
  }
  MESSAGE(compared << " fills compared, worst difference " << worst);
  CHECK(compared > 2000);
  CHECK(worst <= 1);
}

TEST_CASE("every glyph of Inter (wght 100, 400, 900) at 8-128 px is the area of its union within one level") {
  const std::string path = "/usr/share/fonts/truetype/inter-vf/Inter.var.ttf";  // Debian's fonts-inter-variable
  if (!std::filesystem::exists(path)) {
    MESSAGE("skipped: " << path << " is not installed (bash .ci/install-deps)");
    return;
  }
  Font font = Font::open(path);
  Outline outline;
  Polygons polys;
  Rasterizer raster;
  GrayImage ours, reference_image;
  for (const char* weight : {"wght=100", "wght=400", "wght=900"}) {
    font.set_variations(weight);
    for (double px : {8.0, 13.0, 24.0, 48.0, 128.0}) {
      font.set_pixel_size(px);
      int worst = 0, overlapping = 0, accumulation_worst = 0;
      for (int g = 0; g < font.num_glyphs(); ++g) {
        FT_Outline& ft = font.load_outline(static_cast<unsigned>(g));
        if (ft.n_points == 0) continue;
        const Placement place = fit_canvas(ft, 1);
        convert_outline(ft, place, outline);
        flatten(outline, Flattening{}, polys);
        const Overlap overlap = classify_overlap(polys);
        if (overlap == Overlap::None) continue;  // accumulation is exact there (the differential tests)
        ++overlapping;
        ours.resize(place.width, place.height);
        reference_image.resize(place.width, place.height);
        ours.fill(0);
        reference_image.fill(0);
        raster.fill(polys, outline.fill_rule, ours, overlap);
        // The reference: Clipper's union, whose contours do not overlap, filled by accumulation alone.
        raster.fill(reference::filled_region(polys, outline.fill_rule), FillRule::NonZero, reference_image, Overlap::None);
        for (std::size_t i = 0; i < ours.pixels().size(); ++i)
          worst = std::max(worst, std::abs(ours.pixels()[i] - reference_image.pixels()[i]));
        if (g % 7 == 0) {  // and what accumulation alone gives, on a sample
          raster.fill(polys, outline.fill_rule, ours, Overlap::None);
          for (std::size_t i = 0; i < ours.pixels().size(); ++i)
            accumulation_worst = std::max(accumulation_worst, std::abs(ours.pixels()[i] - reference_image.pixels()[i]));
        }
      }
      MESSAGE(std::string(weight) << " " << px << " px: " << overlapping << " glyphs overlap; worst " << worst
                     << " levels from the union (accumulation alone, on a sample: " << accumulation_worst << ")");
      CHECK(overlapping > 500);
      CHECK(worst <= 1);
      CHECK(accumulation_worst > 32);
    }
  }
}

TEST_CASE("hostile: thousands of edges crossing in a few rows take bounded time (the sweep's budget)") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> y(0, 8);
  for (int n : {300, 20000}) {  // tens of thousands of crossings; far more, past the budget
    Polygons p;
    for (int i = 0; i < n; ++i) p.points.push_back({i % 2 ? 63.5 : 0.5, y(rng)});
    p.ends.push_back(static_cast<std::uint32_t>(p.points.size()));
    GrayImage img(64, 8);
    const auto t0 = std::chrono::steady_clock::now();
    Rasterizer().fill(p, FillRule::NonZero, img);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    MESSAGE(n << " edges: " << s << " s");
    CHECK(s < 20);  // about 0.2 s optimized; the bound is for sanitizer builds
  }
}

TEST_CASE("three overlapping boxes 400000 rows tall, filled in bands, are their union in every row") {
  // 131072 rows per band (kBandCells over 8 cells a row): four bands, each sweeping the same six edges.
  // Their union covers x 0.25 .. 2.5: pixels 0.75, 1 and 0.5 in every row (the classical result is 1 in
  // pixel 0: 0.5 + 0.75 clamped).
  const int h = 400000;
  static_assert(kBandCells / 8 < 400000 / 3);
  const Polygons p = polygons({box(0.5, 0, 2.5, h), box(1, 0, 2, h), box(0.25, 0, 1.5, h)});
  const GrayImage img = filled(p, FillRule::NonZero, 3, h);
  for (int y : {0, 1, 131071, 131072, 200000, h - 1}) {
    CAPTURE(y);
    CHECK(img.at(0, y) == level(0.75));
    CHECK(img.at(1, y) == 255);
    CHECK(img.at(2, y) == level(0.5));
  }
  CHECK(filled(p, FillRule::NonZero, 3, h, Overlap::None).at(0, 7) == 255);
}

TEST_CASE("FreeType's auto mode oversamples the glyph flagged OVERLAP_SIMPLE only, and glyphscan is exact on both") {
  // tests/data/overlap-flag.ttf: "A" and "B" are the same two squares 0..600 and 300..900 (of 1000); only A
  // carries the flag. At 11 px the corner pixels where both squares' edges pass are counted twice by plain
  // accumulation (31 levels too dark), less so by the 4x4 path.
  Font font = Font::open(std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/data/overlap-flag.ttf");
  font.set_pixel_size(11);
  auto render = [&](char32_t c, FreeTypeOverlap mode, GrayImage& theirs, GrayImage& ours) {
    FT_Outline& ft = font.load_outline(font.glyph_index(c));
    const Placement place = fit_canvas(ft, 1);
    Outline o;
    convert_outline(ft, place, o);
    theirs.resize(place.width, place.height);
    ours.resize(place.width, place.height);
    Renderer().render(o, kDefaultTolerancePx, ours);
    freetype_render(font.library(), ft, place.origin, std::nullopt, theirs, mode);
  };
  GrayImage a_auto, a_off, b_auto, b_force, ours_a, ours_b;
  render(U'A', FreeTypeOverlap::Auto, a_auto, ours_a);
  render(U'A', FreeTypeOverlap::Off, a_off, ours_a);
  render(U'B', FreeTypeOverlap::Auto, b_auto, ours_b);
  render(U'B', FreeTypeOverlap::Force, b_force, ours_b);
  auto same = [](const GrayImage& x, const GrayImage& y) { return diff_stats(x, y).max_diff == 0; };
  CHECK(!same(a_auto, a_off));  // flagged: auto is the 4x4 path
  CHECK(same(a_auto, b_force));  // the same outline forced
  CHECK(same(b_auto, a_off));    // unflagged: auto is the plain path
  CHECK(same(ours_a, ours_b));   // ours does not look at the flag
  CHECK(diff_stats(ours_a, a_auto).max_diff < diff_stats(ours_a, a_off).max_diff);
  CHECK(diff_stats(ours_a, a_off).max_diff >= 25);
}

TEST_SUITE_END();
