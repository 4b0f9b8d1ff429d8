// Hostile input: malformed fonts, degenerate and extreme geometry, invalid UTF-8 of every kind, and the
// named limits. Each case ends in a typed Error or a well-defined result, never a crash (the suite also
// runs under AddressSanitizer and UndefinedBehaviorSanitizer in CI).
#include <doctest/doctest.h>

#include <csignal>
#include <filesystem>
#include <cstring>
#include <random>
#include <sys/wait.h>
#include <unistd.h>

#include "glyphscan/font/file_io.hpp"
#include "glyphscan/font/freetype.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/raster.hpp"
#include "glyphscan/raster/utf8.hpp"
#include "glyphscan/text.hpp"
#include "glyphscan/tools/compare.hpp"
#include "glyphscan/tools/inspect.hpp"
#include "glyphscan/tools/lint.hpp"
#include "test_support.hpp"

using namespace glyphscan;

TEST_SUITE_BEGIN("fast-hostile");
using Bytes = std::vector<std::uint8_t>;

namespace {

Bytes dejavu() { return read_file(test::font_path(test::kDejaVu), "font"); }

// The glyph through our pipeline onto a canvas that fits it; its outline is left loaded.
FT_Outline& render_ours(Font& f, unsigned glyph, GrayImage& img, Placement& p) {
  FT_Outline& ft = f.load_outline(glyph);
  p = fit_canvas(ft, 1);
  Outline o;
  convert_outline(ft, p, o);
  img.reset(p.width, p.height);
  Renderer().render(o, kDefaultTolerancePx, img);
  return ft;
}

// Opens the bytes as a font and renders a few glyphs; returns whether it opened. Errors are expected.
bool try_font(const Bytes& bytes) {
  try {
    Font f = Font::from_memory(std::make_shared<const Bytes>(bytes), "hostile");
    f.set_pixel_size(16);
    for (unsigned g = 0; g < std::min(20u, static_cast<unsigned>(f.num_glyphs())); ++g) {
      try {
        GrayImage img;
        Placement p;
        FT_Outline& ft = render_ours(f, g, img, p);
        freetype_render(f.library(), ft, p.origin, std::nullopt, img);
      } catch (const Error&) {
      }
    }
    return true;
  } catch (const Error&) {
    return false;
  }
}

std::uint32_t be32(const Bytes& b, std::size_t at) {
  return std::uint32_t{b[at]} << 24 | std::uint32_t{b[at + 1]} << 16 | std::uint32_t{b[at + 2]} << 8 | b[at + 3];
}
std::uint16_t be16(const Bytes& b, std::size_t at) { return static_cast<std::uint16_t>(b[at] << 8 | b[at + 1]); }

std::size_t table_offset(const Bytes& font, const char* tag) {
  for (int i = 0; i < be16(font, 4); ++i) {
    const std::size_t rec = 12 + 16 * static_cast<std::size_t>(i);
    if (std::memcmp(&font[rec], tag, 4) == 0) return be32(font, rec + 8);
  }
  return 0;
}

}  // namespace

TEST_CASE("truncated and random-byte font files give errors, not crashes") {
  const Bytes full = dejavu();
  for (std::size_t n : {std::size_t{1}, std::size_t{12}, std::size_t{100}, std::size_t{1000}, std::size_t{50000}, full.size() / 2,
                        full.size() - 1}) {
    CAPTURE(n);
    try_font(Bytes(full.begin(), full.begin() + static_cast<long>(n)));
  }
  std::mt19937 rng(8);
  for (int i = 0; i < 50; ++i) {
    Bytes junk(1 + rng() % 4000);
    for (auto& b : junk) b = static_cast<std::uint8_t>(rng());
    CHECK_FALSE(try_font(junk));
  }
  // Random bytes after a genuine header and table directory.
  for (int i = 0; i < 20; ++i) {
    Bytes damaged = full;
    for (int k = 0; k < 200; ++k) damaged[400 + rng() % (damaged.size() - 400)] = static_cast<std::uint8_t>(rng());
    try_font(damaged);
  }
}

TEST_CASE("every hostile seed font (tests/fuzz/make-hostile-fonts.py) opens or is refused, and its glyphs render, inspect and lint" * doctest::test_suite("fast-threads")) {
  int fonts = 0, opened = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/fuzz/corpus/font")) {
    const std::string path = entry.path().string();
    CAPTURE(path);
    ++fonts;
    const Bytes bytes = read_file(path, "font");
    if (!try_font(bytes)) continue;
    ++opened;
    Font f = Font::from_memory(std::make_shared<const Bytes>(bytes), path);
    for (unsigned g = 0; g < std::min(8u, static_cast<unsigned>(f.num_glyphs())); ++g) {
      try {
        (void)lint_glyph(f, g, {});
        const GlyphInfo info = inspect_glyph(f, g, 20, Hinting::None, kDefaultTolerancePx);
        (void)inspect_json(info);
      } catch (const Error&) {
      }
    }
  }
  CHECK(fonts >= 14);
  CHECK(opened >= 8);  // most are valid enough to open: the hostility is inside
}

TEST_CASE("a variable font with its gvar, HVAR or fvar cut short: errors or outlines, no leak (ASan in CI), clones agree") {
  const std::string path = "/usr/share/fonts/truetype/inter-vf/Inter-roman.var.ttf";
  REQUIRE(std::filesystem::exists(path));  // .ci/install-deps installs fonts-inter-variable
  const Bytes whole = read_file(path, "font");
  for (const char* tag : {"gvar", "HVAR", "fvar"}) {
    for (int eighths : {0, 1, 4, 7}) {
      CAPTURE(tag);
      CAPTURE(eighths);
      Bytes cut = whole;
      bool found = false;
      for (int i = 0; i < be16(cut, 4); ++i) {
        const std::size_t rec = 12 + 16 * static_cast<std::size_t>(i);
        if (std::memcmp(&cut[rec], tag, 4) != 0) continue;
        const std::uint32_t length = be32(cut, rec + 12) / 8 * static_cast<std::uint32_t>(eighths);
        for (int b = 0; b < 4; ++b) cut[rec + 12 + static_cast<std::size_t>(b)] = static_cast<std::uint8_t>(length >> (24 - 8 * b));
        found = true;
      }
      REQUIRE(found);
      try {
        Font f = Font::from_memory(std::make_shared<const Bytes>(cut), "cut.ttf");
        try {
          f.set_variations("wght=700");
        } catch (const Error&) {  // no axes left to set
        }
        f.set_pixel_size(16);
        Font twin = f.clone();
        for (unsigned g = 0; g < 30; ++g) {
          try {
            GrayImage img;
            Placement p;
            render_ours(f, g, img, p);
            CHECK(twin.load_outline(g).n_points == f.load_outline(g).n_points);
          } catch (const Error&) {
          }
        }
      } catch (const Error&) {
      }
    }
  }
}

TEST_CASE("a font with one corrupt glyph: the others still render, the bad one is reported") {
  Bytes font = dejavu();
  const std::size_t head = table_offset(font, "head"), loca = table_offset(font, "loca"), glyf = table_offset(font, "glyf");
  REQUIRE((head && loca && glyf));
  const bool long_loca = be16(font, head + 50) == 1;
  Font clean = Font::open(test::font_path(test::kDejaVu));
  const unsigned a = clean.glyph_index(U'A');
  const std::size_t at = glyf + (long_loca ? be32(font, loca + 4 * a) : 2u * be16(font, loca + 2 * a));
  font[at] = 0x7F;  // numberOfContours = 32767: far more contour ends than the glyph's data holds
  font[at + 1] = 0xFF;
  Font broken = Font::from_memory(std::make_shared<const Bytes>(font), "broken.ttf");
  broken.set_pixel_size(24);
  const std::string named = "glyph " + std::to_string(a);
  CHECK_THROWS_WITH_AS(broken.load_outline(a), doctest::Contains(named.c_str()), Error);
  CHECK_NOTHROW(broken.load_outline(broken.glyph_index(U'B')));
  CompareOptions o;
  o.sizes = {12};
  o.glyphs = {a, broken.glyph_index(U'B'), broken.glyph_index(U'C')};
  const CompareReport r = compare_font(broken, o);
  CHECK(r.failed_glyphs == 1);
  CHECK(r.sizes[0].glyphs == 2);
  // In a text, the corrupt glyph becomes .notdef and the rest renders; the image says which failed.
  std::vector<Font> fonts;
  fonts.push_back(std::move(broken));
  TextOptions t;
  t.size_px = 24;
  const TextLayout layout = layout_text(fonts, U"BAC", t);
  const TextImage image = render_text(fonts, layout, t);
  CHECK(image.failed_glyphs == 1);
  CHECK(image.first_failure.find(named) != std::string::npos);
  std::vector<Font> clean_fonts;
  clean_fonts.push_back(Font::open(test::font_path(test::kDejaVu)));
  const TextImage without_a = render_text(clean_fonts, layout_text(clean_fonts, U"B C", t), t);
  long ink = 0, ink_clean = 0;
  for (auto v : image.coverage.pixels()) ink += v;
  for (auto v : without_a.coverage.pixels()) ink_clean += v;
  CHECK(ink > ink_clean);  // B and C, and a .notdef box where A was
}

TEST_CASE("degenerate contours fill nothing and crash nothing") {
  Rasterizer r;
  GrayImage img(10, 10);
  for (const std::vector<Vec2>& poly : std::vector<std::vector<Vec2>>{
           {{5, 5}}, {{1, 1}, {8, 8}}, {{1, 1}, {4, 4}, {8, 8}}, {{3, 3}, {3, 3}, {3, 3}, {3, 3}}, {{0, 5}, {10, 5}, {0, 5}}}) {
    Polygons p;
    p.points.assign(poly.begin(), poly.end());
    p.ends = {static_cast<std::uint32_t>(poly.size())};
    img.fill(0);
    r.fill(p, FillRule::NonZero, img);
    int ink = 0;
    for (auto v : img.pixels()) ink += v;
    CHECK(ink == 0);
  }
}

TEST_CASE("coordinates at and beyond FreeType's 26.6 limits") {
  Font font = Font::open_default();
  for (FT_Pos big : {FT_Pos{1} << 20, FT_Pos{1} << 30, FT_Pos{1} << 40, (FT_Pos{1} << 62)}) {
    CAPTURE(big);
    using test::kOn;
    test::HandOutline hand({{{-big, -big, kOn}, {-big, big, kOn}, {big, big, kOn}, {big, -big, kOn}}});
    FT_Outline& ft = hand.ft;
    const Placement place{8, 8, {256, 256}};
    Outline o;
    GrayImage img(8, 8);
    try {
      convert_outline(ft, place, o);
      o.validate();  // refuses beyond kMaxCoordinatePx
      Renderer().render(o, kDefaultTolerancePx, img);
      CHECK(img.at(4, 4) == 255);  // a huge square covers the canvas
    } catch (const Error& e) {
      CHECK(std::string(e.what()).find("limit") != std::string::npos);
    }
    try {
      freetype_render(font.library(), ft, place.origin, std::nullopt, img);
    } catch (const Error&) {
    }
  }
}

TEST_CASE("non-finite values in user-built outlines are refused") {
  for (double bad : std::initializer_list<double>{NAN, INFINITY, -INFINITY, 1e300}) {
    Outline o;
    o.move_to({0, 0});
    o.quad_to({bad, 1}, {2, 2});
    CHECK_THROWS_AS(o.validate(), Error);
  }
}

TEST_CASE("invalid UTF-8 of every kind becomes U+FFFD, counted, with the first offset") {
  struct Case {
    const char* bytes;
    std::size_t invalid, first;
    std::size_t chars;
  };
  for (const Case& c : {Case{"ok", 0, 0, 2}, Case{"\xc3\xa9", 0, 0, 1}, Case{"\xf0\x9f\x98\x80", 0, 0, 1},
                        Case{"a\x80", 1, 1, 2},                  // stray continuation byte
                        Case{"\xc0\x80", 2, 0, 2},               // overlong NUL (C0 is never valid, 80 stray)
                        Case{"\xe0\x80\x80", 3, 0, 3},           // overlong 3-byte form: E0 then two stray bytes
                        Case{"\xed\xa0\x80", 3, 0, 3},           // UTF-16 surrogate D800
                        Case{"\xf4\x90\x80\x80", 4, 0, 4},       // above U+10FFFF
                        Case{"\xf5\x80", 2, 0, 2},               // F5 never starts a sequence
                        Case{"x\xe2\x82", 1, 1, 2},              // truncated at the end
                        Case{"\xe2\x82x", 1, 0, 2},              // truncated in the middle
                        Case{"\xff\xfe", 2, 0, 2}}) {
    CAPTURE(c.bytes);
    const Utf8Result r = decode_utf8(c.bytes);
    CHECK(r.invalid_count == c.invalid);
    if (c.invalid) CHECK(r.first_invalid_offset == c.first);
    CHECK(r.text.size() == c.chars);
    for (char32_t ch : r.text) CHECK(ch <= 0x10FFFF);
  }
  for (char32_t cp : {U'A', U'\u00e9', U'\u20ac', U'\U0001F600', U'\U0010FFFF'}) CHECK(decode_utf8(encode_utf8(cp)).text == std::u32string(1, cp));
}

TEST_CASE("the named limits refuse with the limit in the message") {
  Font f = Font::open_default();
  CHECK_THROWS_WITH_AS(f.set_pixel_size(25000), doctest::Contains("20000"), Error);
  const std::string canvas_limit = std::to_string(kMaxCanvasPixels), segment_limit = std::to_string(kMaxOutlineSegments),
                    point_limit = std::to_string(kMaxPolygonPoints);
  CHECK_THROWS_WITH_AS(GrayImage(1 << 15, 1 << 15), doctest::Contains(canvas_limit.c_str()), Error);
  Outline many;
  many.move_to({0, 0});
  for (std::size_t i = 0; i <= kMaxOutlineSegments; ++i) many.line_to({double(i % 7), double(i % 5)});
  CHECK_THROWS_WITH_AS(many.validate(), doctest::Contains(segment_limit.c_str()), Error);
  Outline wild;
  wild.move_to({0, 0});
  for (int i = 0; i < 3000; ++i) wild.quad_to({1e6, double(i) * 1e3}, {0, double(i + 1)});
  Polygons p;
  CHECK_THROWS_WITH_AS(flatten(wild, kMinTolerancePx, p), doctest::Contains(point_limit.c_str()), Error);
}

TEST_CASE("a signal in the middle of a write removes the temporary and keeps the target (fork, then raise)") {
  for (int signal_number : {SIGINT, SIGTERM}) {
    test::TempDir tmp;
    const std::string target = tmp.path("out.png");
    write_text_file(target, "the old contents");
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      remove_temporaries_on_signals();
      write_file_atomically(target, [&](std::FILE* f) {
        std::fputs("half of the new", f);
        std::fflush(f);
        std::raise(signal_number);  // the handler removes the temporary and ends the process
      });
      ::_exit(0);  // not reached
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    CHECK(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == signal_number);
    CHECK(tmp.entries() == 1);
    const Bytes kept = read_file(target, "target");
    CHECK(std::string(kept.begin(), kept.end()) == "the old contents");
  }
}

TEST_CASE("an OutputBatch writes all of its files or none, and says what was kept when a rename fails") {
  test::TempDir tmp;
  write_text_file(tmp.path("a.json"), "old");
  {
    OutputBatch batch;
    write_text_file(tmp.path("a.json"), "new");
    write_text_file(tmp.path("b.json"), "b");
    CHECK(tmp.entries() == 3);  // a.json as it was, and two temporaries
    CHECK(read_file(tmp.path("a.json"), "json") == Bytes{'o', 'l', 'd'});
    CHECK_THROWS_AS(write_file_atomically(tmp.path("c.json"), [](std::FILE*) { throw Error("failed on the way"); }), Error);
  }  // no commit: the error ends the batch
  CHECK(tmp.entries() == 1);
  CHECK(read_file(tmp.path("a.json"), "json") == Bytes{'o', 'l', 'd'});
  {
    OutputBatch batch;
    write_text_file(tmp.path("a.json"), "new");
    std::filesystem::create_directory(tmp.path("sub"));
    write_text_file(tmp.path("sub/b.json"), "b");
    write_text_file(tmp.path("c.json"), "c");
    for (const auto& e : std::filesystem::directory_iterator(tmp.path("sub"))) std::filesystem::rename(e.path(), tmp.path("moved"));
    std::filesystem::remove(tmp.path("sub"));  // the second file's directory is gone before the commit
    CHECK_THROWS_WITH_AS(batch.commit(), doctest::Contains("written before it: 1 file"), Error);
    std::filesystem::remove(tmp.path("moved"));
  }
  CHECK(read_file(tmp.path("a.json"), "json") == Bytes{'n', 'e', 'w'});
  CHECK(tmp.entries() == 1);  // c.json's temporary is removed
  {
    OutputBatch batch;
    write_text_file(tmp.path("d.json"), "d");
    batch.commit();
  }
  CHECK(read_file(tmp.path("d.json"), "json") == Bytes{'d'});
}

TEST_SUITE_END();
