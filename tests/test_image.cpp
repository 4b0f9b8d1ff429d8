// Images, PNG round trips, and the atomic-write discipline: failures leave nothing behind.
#include <doctest/doctest.h>

#include <array>
#include <filesystem>
#include <string>

#include "glyphscan/font/file_io.hpp"
#include "glyphscan/font/png.hpp"
#include "glyphscan/raster/error.hpp"
#include "test_support.hpp"

using namespace glyphscan;

TEST_SUITE_BEGIN("fast-image");

TEST_CASE("gray and RGBA PNGs round-trip through libpng") {
  test::TempDir tmp;
  GrayImage g(7, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) g.at(x, y) = static_cast<std::uint8_t>(x * 37 + y * 11);
  write_png(tmp.path("g.png"), g);
  const RgbaImage back = read_png(tmp.path("g.png"));
  REQUIRE(back.width() == 7);
  REQUIRE(back.height() == 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) CHECK(back.at(x, y) == Rgba{g.at(x, y), g.at(x, y), g.at(x, y), 255});

  RgbaImage c(3, 2, Rgba{10, 20, 30, 40});
  c.at(2, 1) = Rgba{255, 0, 128, 0};
  write_png(tmp.path("c.png"), c);
  const RgbaImage cb = read_png(tmp.path("c.png"));
  CHECK(cb.at(0, 0) == Rgba{10, 20, 30, 40});
  CHECK(cb.at(2, 1).a == 0);
  CHECK(tmp.entries() == 2);  // no temporaries left
}

TEST_CASE("PNGs take the fewest channels that hold their colours: gray, gray+alpha, RGB or RGBA, and read back exactly") {
  test::TempDir tmp;
  // The IHDR's colour type, byte 25 of the file: 0 gray, 4 gray+alpha, 2 RGB, 6 RGBA.
  auto color_type = [&](const std::string& name) { return int(read_file(tmp.path(name), "PNG").at(25)); };
  struct Case {
    const char* name;
    Rgba a, b;
    int type;
  } cases[] = {{"gray", {0, 0, 0, 255}, {200, 200, 200, 255}, 0},
               {"gray-alpha", {0, 0, 0, 0}, {90, 90, 90, 128}, 4},
               {"rgb", {200, 30, 10, 255}, {255, 255, 255, 255}, 2},
               {"rgba", {200, 30, 10, 7}, {255, 255, 255, 255}, 6}};
  for (const Case& c : cases) {
    RgbaImage image(5, 3, c.a);
    image.at(4, 2) = c.b;
    write_png(tmp.path(std::string(c.name) + ".png"), image);
    CHECK_MESSAGE(color_type(std::string(c.name) + ".png") == c.type, c.name);
    const RgbaImage back = read_png(tmp.path(std::string(c.name) + ".png"));
    CHECK(back.at(0, 0) == c.a);
    CHECK(back.at(4, 2) == c.b);
    // Text's palette of levels: the same choice from its 256 colours.
    std::array<Rgba, 256> palette;
    for (int i = 0; i < 256; ++i) palette[i] = i % 2 ? c.b : c.a;
    GrayImage levels(6, 2);
    for (int i = 0; i < 12; ++i) levels.pixels()[i] = static_cast<std::uint8_t>(i * 21);
    write_png(tmp.path(std::string(c.name) + "-levels.png"), levels, palette);
    CHECK(color_type(std::string(c.name) + "-levels.png") == c.type);
    const RgbaImage lb = read_png(tmp.path(std::string(c.name) + "-levels.png"));
    for (int i = 0; i < 12; ++i) CHECK(lb.pixels()[i] == palette[levels.pixels()[i]]);
  }
}

TEST_CASE("large PNGs are compressed in parallel bands: the same file for any number of jobs, and it decodes exactly" * doctest::test_suite("fast-threads")) {
  test::TempDir tmp;
  // 700 x 2100 is three bands of 512 KiB as gray and twelve as RGBA; noise and smooth parts, so that both
  // literals and matches reaching back across band seams (through the primed dictionary) occur.
  const int w = 700, h = 2100;
  GrayImage g(w, h);
  std::uint32_t state = 12345;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      state = state * 1664525u + 1013904223u;
      g.at(x, y) = (y / 300) % 2 ? static_cast<std::uint8_t>(state >> 24) : static_cast<std::uint8_t>((x + y) & 0xF0);
    }
  RgbaImage c(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) c.at(x, y) = Rgba{g.at(x, y), static_cast<std::uint8_t>(x), static_cast<std::uint8_t>(y), 200};
  std::array<Rgba, 256> palette;
  for (int i = 0; i < 256; ++i) palette[i] = Rgba{static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(255 - i), 7, static_cast<std::uint8_t>(i / 2)};
  for (int jobs : {1, 2, 3}) {
    const std::string j = std::to_string(jobs);
    write_png(tmp.path("g" + j + ".png"), g, jobs);
    write_png(tmp.path("c" + j + ".png"), c, jobs);
    write_png(tmp.path("p" + j + ".png"), g, palette, jobs);
  }
  for (const char* name : {"g", "c", "p"}) {
    const std::vector<std::uint8_t> one = read_file(tmp.path(std::string(name) + "1.png"), "PNG");
    CHECK(read_file(tmp.path(std::string(name) + "2.png"), "PNG") == one);
    CHECK(read_file(tmp.path(std::string(name) + "3.png"), "PNG") == one);
  }
  const RgbaImage gb = read_png(tmp.path("g2.png")), cb = read_png(tmp.path("c2.png")), pb = read_png(tmp.path("p2.png"));
  REQUIRE(gb.width() == w);
  REQUIRE(gb.height() == h);
  int wrong = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint8_t v = g.at(x, y);
      wrong += gb.at(x, y) != Rgba{v, v, v, 255};
      wrong += cb.at(x, y) != c.at(x, y);
      wrong += pb.at(x, y) != palette[v];
    }
  CHECK(wrong == 0);
}

TEST_CASE("unwritable outputs give a clear error and leave no file behind") {
  test::TempDir tmp;
  const GrayImage g(4, 4);
  CHECK_THROWS_WITH_AS(write_png(tmp.path("no/such/dir/x.png"), g), doctest::Contains("does not exist"), Error);
  CHECK_THROWS_WITH_AS(write_png(tmp.dir().string(), g), doctest::Contains("is a directory"), Error);
  CHECK_THROWS_WITH_AS(write_png("/dev/full", g), doctest::Contains("No space left"), Error);
  CHECK_THROWS_WITH_AS(write_text_file("/dev/full", "hello"), doctest::Contains("/dev/full"), Error);
  CHECK(tmp.entries() == 0);
  CHECK(std::filesystem::is_character_file("/dev/full"));  // the device is still a device
}

TEST_CASE("a failed write keeps the previous file intact") {
  test::TempDir tmp;
  write_text_file(tmp.path("out.txt"), "old");
  CHECK_THROWS(write_file_atomically(tmp.path("out.txt"), [](std::FILE* f) {
    std::fputs("half", f);
    throw Error("stopped halfway");
  }));
  CHECK(read_file(tmp.path("out.txt"), "text") == std::vector<std::uint8_t>{'o', 'l', 'd'});
  CHECK(tmp.entries() == 1);
}

TEST_CASE("canvas sizes are checked against the pixel budget") {
  CHECK_THROWS_WITH_AS(GrayImage(100000, 100000), doctest::Contains("pixel budget"), Error);
  CHECK_THROWS_AS(GrayImage(0, 5), Error);
  CHECK_THROWS_AS(RgbaImage(-1, 5), Error);
  CHECK_NOTHROW(GrayImage(1, 1));
}

TEST_CASE("reading a non-PNG names the file") {
  test::TempDir tmp;
  write_text_file(tmp.path("fake.png"), "not a png");
  CHECK_THROWS_WITH_AS(read_png(tmp.path("fake.png")), doctest::Contains("fake.png' is not a readable PNG"), Error);
}

TEST_SUITE_END();
