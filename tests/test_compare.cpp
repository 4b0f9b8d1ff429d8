// Comparison statistics against hand-computed values, the sweep over whole fonts, and proof that the
// comparison notices a wrong outline or a wrong fill rule (so that it cannot pass by accident).
#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>

#include "glyphscan/font/freetype.hpp"
#include "glyphscan/font/parallel.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/raster.hpp"
#include "glyphscan/text.hpp"
#include "glyphscan/tools/compare.hpp"
#include "glyphscan/tools/lint.hpp"
#include "test_support.hpp"

using namespace glyphscan;

TEST_SUITE_BEGIN("fast-compare");

TEST_CASE("difference statistics on tiny images, by hand") {
  GrayImage a(3, 2), b(3, 2);
  // a: 0 10 255 / 0 0 100 ; b: 0 13 200 / 0 0 100
  a.at(1, 0) = 10;
  a.at(2, 0) = 255;
  a.at(2, 1) = 100;
  b.at(1, 0) = 13;
  b.at(2, 0) = 200;
  b.at(2, 1) = 100;
  const DiffStats s = diff_stats(a, b);
  CHECK(s.pixels == 6);
  CHECK(s.inked == 3);  // pixels where either has ink
  CHECK(s.max_diff == 55);
  CHECK(s.mean_diff == doctest::Approx((3 + 55 + 0) / 3.0));
  CHECK(s.rms == doctest::Approx(std::sqrt((9 + 3025 + 0) / 3.0)));
  CHECK(s.psnr == doctest::Approx(20 * std::log10(255 / std::sqrt(3034 / 3.0))));
  CHECK(s.within2 == 1);
  CHECK(s.over2 == 2);
  CHECK(s.over8 == 1);
  CHECK(s.over32 == 1);
  CHECK(s.ink_a == doctest::Approx(365 / 255.0));
  CHECK(s.ink_b == doctest::Approx(313 / 255.0));
  const DiffStats same = diff_stats(a, a);
  CHECK(same.max_diff == 0);
  CHECK(std::isinf(same.psnr));
  DiffStats merged = s;
  merged.merge(same);
  CHECK(merged.inked == 6);
  CHECK(merged.mean_diff == doctest::Approx(58 / 6.0));
  CHECK_THROWS_AS(diff_stats(a, GrayImage(2, 2)), Error);
}

TEST_CASE("the comparison notices an outline shifted by a quarter pixel") {
  Font font = Font::open(test::font_path(test::kDejaVu));
  font.set_pixel_size(24);
  int noticed = 0, tried = 0;
  for (char32_t c : {U'H', U'o', U'g', U'E'}) {
    FT_Outline& ft = font.load_outline(font.glyph_index(c));
    const Placement place = compare_placement(ft, 0, 1);
    Outline o;
    convert_outline(ft, place, o);
    o.translate({0.25, 0});
    GrayImage ours(place.width, place.height), theirs(place.width, place.height);
    Renderer().render(o, kDefaultTolerancePx, ours);
    freetype_render(font.library(), ft, place.origin, std::nullopt, theirs);
    const DiffStats s = diff_stats(ours, theirs);
    ++tried;
    noticed += s.max_diff >= 60 && s.mean_diff > 10;  // a quarter of full coverage along every vertical edge
  }
  CHECK(noticed == tried);
}

TEST_CASE("the comparison notices a wrong fill rule") {
  // Two overlapping squares in one outline: non-zero fills the overlap, even-odd leaves it empty.
  using test::kOn;
  test::HandOutline hand({{{0, 0, kOn}, {640, 0, kOn}, {640, 640, kOn}, {0, 640, kOn}},
                          {{320, 320, kOn}, {960, 320, kOn}, {960, 960, kOn}, {320, 960, kOn}}});
  FT_Outline& ft = hand.ft;
  Font font = Font::open_default();
  const Placement place = fit_canvas(ft, 2);
  Outline o;
  convert_outline(ft, place, o);
  o.fill_rule = FillRule::EvenOdd;
  GrayImage ours(place.width, place.height), theirs(place.width, place.height);
  Renderer().render(o, kDefaultTolerancePx, ours);
  freetype_render(font.library(), ft, place.origin, FillRule::NonZero, theirs);
  const DiffStats wrong = diff_stats(ours, theirs);
  CHECK(wrong.max_diff == 255);
  CHECK(wrong.over32 == 25);  // the 5 x 5 px overlap
  freetype_render(font.library(), ft, place.origin, FillRule::EvenOdd, theirs);
  CHECK(diff_stats(ours, theirs).max_diff <= 1);
}

TEST_CASE("compare_font sweeps both bundled fonts at 8-128 px within the measured thresholds" * doctest::test_suite("fast-threads")) {
  struct Case {
    const char* file;
    int max_diff;
    double mean_diff;
    int min_overlapping, max_overlapping;  // glyphs whose contours overlap or touch (measured: DejaVu Sans
                                           // 82-102 by size, composites such as Ǭ ǭ Ơ ơ Ş; Cantarell none)
  };
  // Achieved with FreeType 2.12.1 on the glyphs without overlaps (one level of max and 0.02 of mean above
  // what we measured); where contours overlap FreeType counts them twice and we do not, so there the
  // figure that matters is the distance to the exact area.
  for (const Case& c : {Case{test::kDejaVu, 38, 2.22, 80, 105}, Case{test::kCantarell, 68, 4.69, 0, 0}}) {
    Font font = Font::open(test::font_path(c.file));
    CompareOptions o;
    o.sizes = {8, 12, 16, 24, 32, 48, 64, 128};
    o.jobs = 2;
    o.truth = true;
    const CompareReport r = compare_font(font, o);
    CHECK(r.failed_glyphs == 0);
    REQUIRE(r.sizes.size() == 8);
    CHECK(r.glyphs.size() == 8 * static_cast<std::size_t>(font.num_glyphs()));
    for (std::size_t k = 0; k < r.sizes.size(); ++k) {
      const SizeSummary& s = r.sizes[k];
      GlyphGroup plain;
      for (std::size_t i = 0; i < static_cast<std::size_t>(font.num_glyphs()); ++i)
        if (const GlyphComparison& g = r.glyphs[k * font.num_glyphs() + i]; !g.overlapping && g.error.empty()) plain.add(g);
      MESSAGE(std::string(c.file) << " " << s.px << " px, without overlaps: max " << plain.stats.max_diff << ", mean "
                                  << plain.stats.mean_diff << "; truth: ours " << s.ours_truth.max_diff << "/"
                                  << s.ours_truth.mean_diff << ", FreeType " << s.freetype_truth.max_diff << "/"
                                  << s.freetype_truth.mean_diff << "; " << s.overlapping.glyphs << " overlapping, FreeType "
                                  << s.overlapping.freetype_truth.max_diff << " from the truth there");
      CHECK(plain.glyphs + s.overlapping.glyphs == s.glyphs);
      CHECK(s.overlapping.glyphs >= c.min_overlapping);
      CHECK(s.overlapping.glyphs <= c.max_overlapping);
      CHECK(plain.stats.max_diff <= c.max_diff);
      CHECK(plain.stats.mean_diff <= c.mean_diff);
      // We are closer to the exact coverage than FreeType at every size, and within a level of it,
      // overlapping glyphs included.
      CHECK(s.ours_truth.mean_diff < s.freetype_truth.mean_diff);
      CHECK(s.ours_truth.max_diff <= 1);
      CHECK(s.overlapping.ours_truth.max_diff <= 1);
      if (c.max_overlapping) CHECK(s.overlapping.freetype_truth.max_diff > 32);
    }
  }
}

TEST_CASE("compare_font with FreeType-matching flattening and phases stays within 2 levels" * doctest::test_suite("fast-threads")) {
  Font font = Font::open(test::font_path(test::kCantarell));
  CompareOptions o;
  o.sizes = {9, 20};
  o.phases = 4;
  o.jobs = 2;
  o.flattening.mode = FlattenMode::FreeType;
  const CompareReport r = compare_font(font, o);
  for (const SizeSummary& s : r.sizes) CHECK(s.stats.max_diff <= 2);
  CHECK(r.glyphs.front().stats.pixels > 0);
}

TEST_CASE("the picture helpers draw three panels and a sheet") {
  GrayImage a(4, 3), b(4, 3);
  a.at(1, 1) = 200;
  b.at(2, 1) = 100;
  const RgbaImage t = diff_triptych(a, b, 2);
  CHECK(t.width() == 3 * 8 + 2 * 6);
  CHECK(t.height() == 6);
  const int third = 2 * (8 + 6);
  CHECK(t.at(third + 2, 2).r == 255);  // ours has more ink: red
  CHECK(t.at(third + 2, 2).b < 255);
  CHECK(t.at(third + 4, 2).b == 255);  // FreeType has more ink: blue
  CHECK(t.at(third + 4, 2).r < 255);
  const RgbaImage sheet = contact_sheet({t, t, t}, 2);
  CHECK(sheet.width() > 2 * t.width());
  CHECK(sheet.height() > 2 * t.height());
}

TEST_CASE("parallel_for runs every item once, gives each thread its own state, and rethrows a worker's error" * doctest::test_suite("fast-threads")) {
  for (int jobs : {1, 2, 5}) {
    std::vector<int> hits(1000, 0);
    parallel_for(hits.size(), jobs, [&](std::size_t i) { hits[i] += static_cast<int>(i % 7) + 1; });
    int wrong = 0;
    for (std::size_t i = 0; i < hits.size(); ++i) wrong += hits[i] != static_cast<int>(i % 7) + 1;
    CHECK(wrong == 0);

    std::atomic<int> states{0};
    std::vector<int> owner(300, -1);
    parallel_for_workers(owner.size(), jobs, [&]() -> std::function<void(std::size_t)> {
      const int id = states.fetch_add(1);
      return [&owner, id](std::size_t i) { owner[i] = id; };
    });
    CHECK(states.load() >= 1);
    CHECK(states.load() <= jobs);
    CHECK(std::count(owner.begin(), owner.end(), -1) == 0);

    std::atomic<int> ran{0};
    CHECK_THROWS_WITH_AS(parallel_for(100000, jobs,
                                      [&](std::size_t i) {
                                        ran.fetch_add(1);
                                        if (i == 10) throw Error("item 10 failed");
                                        // Later items take a while, so the other threads cannot finish
                                        // them all while the exception is still being thrown (slow under
                                        // the sanitizers): the check below then depends on no timing.
                                        if (i > 100) std::this_thread::sleep_for(std::chrono::microseconds(200));
                                      }),
                         "item 10 failed", Error);
    CHECK(ran.load() < 100000);  // the others stopped taking items
  }
  parallel_for(0, 4, [](std::size_t) { FAIL("no items, no calls"); });
}

TEST_CASE("threads: compare, lint and text of a variable font at a non-default instance, a collection and a CFF font" * doctest::test_suite("fast-threads")) {
  // FreeType allocates a variable face's blend data lazily, so reading the shared face from workers
  // raced (a SIGSEGV in Font::clone); clone() now sets the instance from the Font's own record.
  // ThreadSanitizer runs this test in CI (.ci/sanitize).
  struct Case {
    std::string path;
    int face;
    const char* variations;
  };
  const Case cases[] = {{"/usr/share/fonts/truetype/inter-vf/Inter.var.ttf", 0, "wght=700"},
                        {"/usr/share/fonts/truetype/wqy/wqy-microhei.ttc", 1, nullptr},
                        {test::font_path(test::kCantarell), 0, nullptr}};
  for (const Case& c : cases) {
    CAPTURE(c.path);
    REQUIRE(std::filesystem::exists(c.path));  // .ci/install-deps installs them
    Font font = Font::open(c.path, c.face);
    if (c.variations) font.set_variations(c.variations);
    CompareOptions o;
    o.sizes = {12, 23};
    o.jobs = 2;
    o.truth = true;
    for (unsigned g = 0; g < 120; ++g) o.glyphs.push_back(g);
    const CompareReport r = compare_font(font, o);
    CHECK(r.failed_glyphs == 0);
    for (const SizeSummary& s : r.sizes) CHECK(s.ours_truth.max_diff <= 1);
    const std::vector<LintResult> issues = lint_font(font, o.glyphs, LintOptions{}, 2);
    CHECK(issues.size() == o.glyphs.size());
    // Text: paragraphs shaped on two threads, each with its own clones of the fonts, then composited on two.
    std::vector<Font> fonts;
    fonts.push_back(font.clone());
    TextOptions t;
    t.size_px = 14;
    t.width = 300;
    t.jobs = 2;
    std::u32string text;
    while (text.size() < 2 * kParallelTextChars) text += U"Glyph scan 字形 ffi\n";
    const TextImage image = render_text(fonts, layout_text(fonts, text, t), t);
    CHECK(image.coverage.height() > 100);
    std::vector<std::thread> threads;
    std::atomic<int> same{0};
    const std::string label = font.instance_label();
    for (int k = 0; k < 2; ++k)
      threads.emplace_back([&] {
        for (int n = 0; n < 20; ++n) same += font.clone().instance_label() == label;
      });
    for (std::thread& th : threads) th.join();
    CHECK(same == 40);
  }
}

TEST_CASE("compare's progress counts work, not glyphs: a glyph weighs 16 + px + px^2 / 32, and it ends at the total" * doctest::test_suite("fast-threads")) {
  Font font = Font::open_default();
  CompareOptions o;
  o.sizes = {8, 128};
  o.glyphs = {36, 37, 38};
  o.jobs = 2;
  std::size_t last_done = 0, last_total = 0, calls = 0;
  std::mutex m;
  compare_font(font, o, [&](std::size_t done, std::size_t total) {
    std::lock_guard<std::mutex> lock(m);
    CHECK(done <= total);
    last_done = done;
    last_total = total;
    ++calls;
  });
  CHECK(calls > 0);
  CHECK(last_total == 3 * (16 + 8 + 2) + 3 * (16 + 128 + 512));
  CHECK(last_done == last_total);
}

TEST_SUITE_END();
