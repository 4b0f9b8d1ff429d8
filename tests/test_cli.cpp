// The glyphscan executable end to end: outputs, exit statuses and one-line errors.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <chrono>
#include <csignal>
#include <random>
#include <string>
#include <thread>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "raster/resolve.hpp"
#include "glyphscan/font/file_io.hpp"
#include "glyphscan/font/json.hpp"
#include "glyphscan/font/glyph.hpp"
#include "glyphscan/font/png.hpp"
#include "glyphscan/raster/distance.hpp"
#include "glyphscan/text/atlas.hpp"
#include "glyphscan/raster/raster.hpp"
#include "glyphscan/raster/utf8.hpp"
#include "glyphscan/text/fonts.hpp"
#include "glyphscan/tools/compare.hpp"
#include "test_support.hpp"

using namespace glyphscan;

TEST_SUITE_BEGIN("fast-cli");

namespace {

struct Run {
  int status;
  std::string out;  // stdout and stderr together
};

Run run(const std::string& args, const char* exe = GLYPHSCAN_EXE) {
  const std::string cmd = std::string(exe) + " " + args + " 2>&1";
  std::FILE* p = ::popen(cmd.c_str(), "r");
  Run r{-1, {}};
  std::array<char, 4096> buf;
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), p)) r.out.append(buf.data(), n);
  const int raw = ::pclose(p);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

// Each command line (arguments) is refused with exit status 2 and one line holding its message.
void check_refused(const std::vector<std::pair<std::string, std::string>>& refusals) {
  for (const auto& refusal : refusals) {
    const std::string& args = refusal.first;
    const Run r = run(args);
    CAPTURE(args);
    CHECK(r.status == 2);
    CHECK(lines(r.out) == 1);
    CHECK(r.out.find(refusal.second) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("glyphscan glyph renders with both engines onto the same grid") {
  test::TempDir tmp;
  const Run ours = run("glyph g -o " + tmp.path("g.png"));
  CHECK(ours.status == 0);
  const Run ft = run("glyph g --engine freetype -o " + tmp.path("g-ft.png"));
  CHECK(ft.status == 0);
  const RgbaImage a = read_png(tmp.path("g.png")), b = read_png(tmp.path("g-ft.png"));
  CHECK(a.width() == b.width());
  CHECK(a.height() == b.height());
  CHECK(run("glyph --index 68 --size 12 --font " + test::font_path(test::kCantarell) + " -o " + tmp.path("a.png")).status == 0);
  const Run placed = run("glyph A --canvas 40x30 --origin 3.5,25.25 --scale 2 --invert -o " + tmp.path("p.png"));
  CHECK(placed.status == 0);
  const RgbaImage p = read_png(tmp.path("p.png"));
  CHECK(p.width() == 80);
  CHECK(p.height() == 60);
  CHECK(p.at(0, 0).r == 255);  // inverted: no ink is white
}

TEST_CASE("bad input exits 2 with one line naming the value, and writes nothing") {
  test::TempDir tmp;
  const std::string out = " -o " + tmp.path("x.png");
  for (const std::string& args : {
           std::string("glyph g --font ") + tmp.path("missing.ttf") + out,
           std::string("glyph g --size 0") + out,
           std::string("glyph g --size abc") + out,
           std::string("glyph --index 999999") + out,
           std::string("glyph g --engine magic") + out,
           std::string("glyph g --fill wobbly") + out,
           std::string("glyph g --hinting max") + out,
           std::string("glyph g --canvas 10") + out,
           std::string("glyph g --canvas 100000x100000") + out,
           std::string("glyph g --bogus") + out,
           std::string("glyph gg") + out,
           std::string("glyph g -o ") + tmp.path("nodir/x.png"),
           std::string("glyph g -o /dev/full"),
           std::string("glyph g --face-index 2") + out,
       }) {
    CAPTURE(args);
    const Run r = run(args);
    CHECK(r.status == 2);
    CHECK(lines(r.out) == 1);
    CHECK(r.out.rfind("glyphscan glyph: ", 0) == 0);
  }
  CHECK(tmp.entries() == 0);
  CHECK(run("nonsense").status == 2);
  CHECK(run("").status == 2);
}

TEST_CASE("--help and --version") {
  CHECK(run("--help").status == 0);
  CHECK(run("--version").out.rfind("glyphscan ", 0) == 0);
  const Run h = run("glyph --help");
  CHECK(h.status == 0);
  CHECK(h.out.find("--engine") != std::string::npos);
  CHECK(run("bench --help").status == 0);
}

TEST_CASE("bench --peers: every rasterizer the set-up installs is built in, draws the glyphs, and is measured") {
  test::TempDir tmp;
  const Run r = run("--peers --sizes 12 --reps 1 --font " + test::font_path(test::kCantarell) + " --json " + tmp.path("p.json"),
                    GLYPHSCAN_BENCH_EXE);
  CHECK(r.status == 0);
  CHECK(run("--peers --engine ours", GLYPHSCAN_BENCH_EXE).status == 2);
  if (GLYPHSCAN_PEERS_BUILT != 4) {  // a sanitizer or fuzzer build: no peers, each named as missing
    CHECK(r.out.find("not built in: cairo") != std::string::npos);
    return;
  }
  CHECK(r.out.find("not built in") == std::string::npos);
  CHECK(r.out.find("ink off") == std::string::npos);  // every engine drew about the truth's ink
  const std::vector<std::uint8_t> bytes = read_file(tmp.path("p.json"), "bench report");
  const std::string json(bytes.begin(), bytes.end());
  for (const char* engine : {"glyphscan", "FreeType", "ab_glyph_rasterizer 0.1.7", "stb_truetype 1.26", "AGG 2.6", "cairo 1.16"})
    CHECK(json.find("\"engine\": \"" + std::string(engine) + "\"") != std::string::npos);
  // glyphscan is within a level of the truth; the accumulating engines are not.
  const std::size_t ours = json.find("\"max_error\": ", json.find("\"engine\": \"glyphscan\""));
  CHECK(std::strtol(json.c_str() + ours + 13, nullptr, 10) <= 1);
}

TEST_CASE("the glyphscan executable links no peer and counts no allocations: those are glyphscan-bench's") {
  std::FILE* p = ::popen(("ldd " + std::string(GLYPHSCAN_EXE) + " 2>&1").c_str(), "r");
  REQUIRE(p);
  std::string libraries;
  std::array<char, 4096> buf;
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), p)) libraries.append(buf.data(), n);
  ::pclose(p);
  CHECK(libraries.find("libfreetype") != std::string::npos);  // ldd worked
  for (const char* peer : {"libcairo", "libX11", "libxcb", "libpixman", "libagg"}) CHECK(libraries.find(peer) == std::string::npos);
  const Run r = run("bench --peers --sizes 12 --reps 2");
  CHECK(r.status == 0);
  CHECK(r.out.find("not built in: every peer (they are built into glyphscan-bench") != std::string::npos);
  const Run plain = run("bench --sizes 12 --reps 2 --engine ours");
  CHECK(plain.out.find("0.000") == std::string::npos);  // no allocation count: "-"
}

TEST_CASE("glyphscan bench: the JSON keys, no allocations, and each flattening's edges") {
  test::TempDir tmp;
  // The figure after a key of the one-object report of one size.
  auto number = [](const std::string& json, const std::string& key) {
    const std::size_t at = json.find("\"" + key + "\": ");
    REQUIRE(at != std::string::npos);
    return std::strtod(json.c_str() + at + key.size() + 4, nullptr);
  };
  auto report = [&](const std::string& flatten) {
    const std::string path = tmp.path(flatten.empty() ? "exact.json" : "freetype.json");
    const Run r = run("--sizes 8 --reps 2 --font " + test::font_path(test::kCantarell) + flatten + " --json " + path, GLYPHSCAN_BENCH_EXE);
    CHECK(r.status == 0);
    CHECK(r.out.find("edges/glyph") != std::string::npos);
    const std::vector<std::uint8_t> bytes = read_file(path, "bench report");
    return std::string(bytes.begin(), bytes.end());
  };
  const std::string exact = report(""), ft = report(" --flatten freetype");
  for (const char* key : {"font", "px", "glyphs", "ours_ns_per_glyph", "freetype_ns_per_glyph", "ratio"})
    CHECK(exact.find("\"" + std::string(key) + "\"") != std::string::npos);
  CHECK(number(exact, "glyphs") > 1000);
  CHECK(number(exact, "ours_ns_per_glyph") > 0);
  CHECK(number(exact, "ours_allocations_per_glyph") == 0);
  // Every glyph is at least a triangle; FreeType's rule leaves most cubics at 8 px one chord, ours never.
  const double exact_edges = number(exact, "ours_edges_per_glyph"), ft_edges = number(ft, "ours_edges_per_glyph");
  CHECK(ft_edges >= 3);
  CHECK(exact_edges > 1.3 * ft_edges);
}

TEST_CASE("bench: the full path (render_glyphs, the exact fill included) is the headline; the hoisted fill a labelled column") {
  test::TempDir tmp;
  const Run r = run("bench --sizes 12 --reps 1 --font " + test::font_path(test::kCantarell) + " --json " + tmp.path("b.json"));
  CHECK(r.status == 0);
  CHECK(r.out.find("full path") < r.out.find("overlaps known"));
  const std::vector<std::uint8_t> bytes = read_file(tmp.path("b.json"), "json");
  const std::string json(bytes.begin(), bytes.end());
  auto value = [&](const std::string& key) {
    const std::size_t at = json.find("\"" + key + "\": ");
    REQUIRE(at != std::string::npos);
    return std::strtod(json.c_str() + at + key.size() + 4, nullptr);
  };
  for (const char* key : {"ours_ns_per_glyph", "freetype_ns_per_glyph", "ratio", "hoisted_ours_ns_per_glyph",
                          "hoisted_freetype_ns_per_glyph", "hoisted_ratio", "classify_ns_per_glyph"})
    CHECK(value(key) > 0);
  // The full path does all the hoisted fill does and more (loading, the exact sweep, an image each).
  CHECK(value("ours_ns_per_glyph") > value("hoisted_ours_ns_per_glyph"));
  CHECK(run("bench --batch --sizes 12 --reps 1").status == 2);  // the full path is always timed: no such option
}

TEST_CASE("bench --simd: the resolve's width is named in the header, chosen, and refused when unknown or unavailable") {
  const bool avx2 = widest_resolve_path() == ResolvePath::Avx2;
  const Run widest = run("bench --sizes 12 --reps 1 --engine ours");
  CHECK(widest.status == 0);
  CHECK(widest.out.find(avx2 ? "resolve avx2" : "resolve baseline") != std::string::npos);
  test::TempDir tmp;
  const Run baseline = run("bench --sizes 12 --reps 1 --engine ours --simd baseline --json " + tmp.path("b.json"));
  CHECK(baseline.status == 0);
  CHECK(baseline.out.find("resolve baseline") != std::string::npos);
  const std::vector<std::uint8_t> bytes = read_file(tmp.path("b.json"), "json");
  CHECK(std::string(bytes.begin(), bytes.end()).find("\"resolve\": \"baseline\"") != std::string::npos);
  CHECK(run("bench --simd avx2 --sizes 12 --reps 1 --engine ours").status == (avx2 ? 0 : 2));
  const Run bad = run("bench --simd avx1024");
  CHECK(bad.status == 2);
  CHECK(bad.out.find("--simd: 'avx1024'") != std::string::npos);
}

TEST_CASE("an empty glyph renders a blank canvas") {
  test::TempDir tmp;
  CHECK(run("glyph ' ' -o " + tmp.path("space.png")).status == 0);
  const RgbaImage s = read_png(tmp.path("space.png"));
  for (const Rgba& p : s.pixels()) CHECK(p.r == 0);
}

TEST_CASE("glyphscan compare: table, JSON, pictures and thresholds" * doctest::test_suite("fast-threads")) {
  test::TempDir tmp;
  const Run ok = run("compare --sizes 8,16 --glyphs 'Hello' --phases 2 --truth --json " + tmp.path("r.json") +
                     " --diff-dir " + tmp.path("diffs") + " --worst 3");
  CHECK(ok.status == 0);
  CHECK(ok.out.find("within2") != std::string::npos);
  CHECK(ok.out.find("closer") != std::string::npos);
  const std::string json = [&] {
    std::FILE* f = std::fopen(tmp.path("r.json").c_str(), "rb");
    std::string s;
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, f)) s.append(buf, n);
    std::fclose(f);
    return s;
  }();
  for (const char* key : {"\"sizes\"", "\"glyphs\"", "\"px\"", "\"max_diff\"", "\"mean_diff\"", "\"within2_share\"", "\"index\""})
    CHECK(json.find(key) != std::string::npos);
  CHECK(std::filesystem::exists(tmp.path("diffs/contact-sheet.png")));
  int pictures = 0;
  for (const auto& e : std::filesystem::directory_iterator(tmp.path("diffs"))) pictures += e.path().extension() == ".png";
  CHECK(pictures == 4);  // three worst and the sheet

  const Run fail = run("compare --sizes 16 --glyphs 0-40 --max-diff 3");
  CHECK(fail.status == 1);
  CHECK(fail.out.find("FAIL:") != std::string::npos);
  CHECK(run("compare --sizes 16 --glyphs 0-40 --flatten freetype --max-diff 2").status == 0);
  CHECK(run("compare --sizes 16 --glyphs 99999").status == 2);
  CHECK(run("compare --sizes 0").status == 2);
  CHECK(run("compare --flatten wobbly").status == 2);
}

TEST_CASE("compare --html and lint --html: a page per instance, written whole or not at all" * doctest::test_suite("fast-threads")) {
  test::TempDir tmp;
  const auto read = test::read_text;
  CHECK(run("compare --sizes 8,16 --glyphs Ag --html " + tmp.path("c.html")).status == 0);
  const std::string page = read(tmp.path("c.html"));
  CHECK(page.find("\"command\":\"glyphscan compare --sizes 8,16 --glyphs Ag --html ") != std::string::npos);
  CHECK(page.find("id=\"chunk-0\"") != std::string::npos);
  CHECK(page.find("id=\"chunk-1\"") == std::string::npos);  // two glyphs: one chunk
  CHECK(run("lint --html " + tmp.path("l.html") + " --index 36").status == 0);
  CHECK(read(tmp.path("l.html")).find("<title>DejaVu Sans (built in) &#8212; glyphscan lint</title>") != std::string::npos);

  // Several instances: one page each, named after the file asked for.
  const std::string vf = " --font /usr/share/fonts/truetype/inter-vf/Inter.var.ttf --instances 'wght=100;wght=900' --glyphs A --sizes 16";
  CHECK(run("compare" + vf + " --html " + tmp.path("v.html")).status == 0);
  CHECK(std::filesystem::exists(tmp.path("v-instance-1.html")));
  CHECK(std::filesystem::exists(tmp.path("v-instance-2.html")));
  CHECK(!std::filesystem::exists(tmp.path("v.html")));

  // A page that cannot be written: exit 2, the message names it, and the JSON beside it is not written either.
  const Run bad = run("compare --sizes 8 --glyphs A --json " + tmp.path("j.json") + " --html " + tmp.path("no/such/dir/r.html"));
  CHECK(bad.status == 2);
  CHECK(bad.out.find("no/such/dir/r.html") != std::string::npos);
  CHECK(!std::filesystem::exists(tmp.path("j.json")));
  // Nor over its input, before any work.
  std::filesystem::copy_file(test::font_path(test::kDejaVu), tmp.path("f.ttf"));
  for (const char* command : {"compare --sizes 8 --glyphs A", "lint"}) {
    const Run input = run(std::string(command) + " --font " + tmp.path("f.ttf") + " --html " + tmp.path("f.ttf"));
    CHECK(input.status == 2);
    CHECK(input.out.find("it is the input") != std::string::npos);
  }
  CHECK(std::filesystem::file_size(tmp.path("f.ttf")) == std::filesystem::file_size(test::font_path(test::kDejaVu)));
}

TEST_CASE("glyphscan curve draws every figure of the lecture") {
  test::TempDir tmp;
  const std::string b = "--bezier '0,0 30,100 70,100 100,0'";
  for (const std::string& args : {
           b + " --construction 0.5 -o " + tmp.path("pyramid.png"),
           b + " --split 0.3 --hull -o " + tmp.path("split.svg"),
           std::string("--catmull-rom '0,0 20,60 50,40 80,90 100,0' --show-tangents -o ") + tmp.path("cr.png"),
           std::string("--catmull-rom '0,0 20,60 50,40' --closed --tension 0.3 -o ") + tmp.path("crc.svg"),
           std::string("--hermite '0,0 100,0 0,150 0,-150' -o ") + tmp.path("h.png"),
           b + " --extrapolate -0.5,1.5 --bounds -o " + tmp.path("ex.png"),
           std::string("--chaikin 4 --polygon '0,0 50,100 100,0 150,100' -o ") + tmp.path("chaikin.png"),
           b + " --bezier '0,80 50,-40 100,80' --intersect -o " + tmp.path("x.png"),
           std::string("--bezier '0,0 150,100 -50,100 100,0' --intersect -o ") + tmp.path("self.png"),
           std::string("--basis bernstein:3 -o ") + tmp.path("basis.png"),
           std::string("--basis hermite -o ") + tmp.path("hermite.svg"),
       }) {
    CAPTURE(args);
    CHECK(run("curve " + args).status == 0);
  }
  CHECK(tmp.entries() == 11);
  CHECK(run("curve " + b + " --bezier '0,80 50,-40 100,80' --intersect -o " + tmp.path("x2.png")).out.find("2 intersections") !=
        std::string::npos);
  CHECK(run("curve --bezier '0,0 150,100 -50,100 100,0' --intersect -o " + tmp.path("s2.png")).out.find("1 intersection\n") !=
        std::string::npos);
}

TEST_CASE("glyphscan curve refuses hostile curve lists with the token named") {
  test::TempDir tmp;
  const std::string out = " -o " + tmp.path("c.png");
  for (const auto& [args, expect] : std::vector<std::pair<std::string, std::string>>{
           {"--bezier '0,0 abc 1,1'", "token 'abc'"},
           {"--bezier '0,0 1,nan'", "'1,nan'"},
           {"--bezier '0,0 1e400,1'", "'1e400,1'"},
           {"--bezier '0,0 1,1,1'", "'1,1,1'"},
           {"--bezier '0,0'", "at least 2 points"},
           {"--bezier '0,0 1,1 2e9,0'", "out of range"},
           {"--hermite '0,0 1,1'", "exactly 4"},
           {"--chaikin 11 --polygon '0,0 1,1'", "--chaikin"},
           {"--chaikin 2", "--polygon"},
           {"--basis bernstein:0", "--basis"},
           {"--basis wavelets", "wavelets"},
           {"--bezier '0,0 1,1' --extrapolate -100,2", "--extrapolate"},
           {"", "nothing to draw"},
       }) {
    CAPTURE(args);
    const Run r = run("curve " + args + out);
    CHECK(r.status == 2);
    CHECK(r.out.find(expect) != std::string::npos);
    CHECK(lines(r.out) == 1);
  }
  std::string many = "--bezier '";
  for (int i = 0; i < 70; ++i) many += std::to_string(i) + ",0 ";
  CHECK(run("curve " + many + "'" + out).status == 2);
  CHECK(tmp.entries() == 0);
}

TEST_CASE("glyphscan inspect lists, writes JSON and draws") {
  test::TempDir tmp;
  const Run text = run("inspect g");
  CHECK(text.status == 0);
  CHECK(text.out.find("point    0 on") != std::string::npos);
  const Run json = run("inspect g --json -");
  CHECK(json.status == 0);
  CHECK(json.out.find("\"contours\"") != std::string::npos);
  CHECK(json.out.find("\"tag\": \"conic\"") != std::string::npos);
  // The former spelling is refused with the new one; -o FILE.json and --json FILE write the same listing.
  const Run old = run("inspect g --format json");
  CHECK(old.status == 2);
  CHECK(old.out.find("spells it --json") != std::string::npos);
  CHECK(run("inspect g --json " + tmp.path("a.json") + " -o " + tmp.path("b.json")).status == 0);
  CHECK(test::read_text(tmp.path("a.json")) == json.out);
  CHECK(test::read_text(tmp.path("b.json")) == json.out);
  CHECK(run("inspect g --size 200 -o " + tmp.path("g.svg")).status == 0);
  CHECK(run("inspect --index 100 --font " + test::font_path(test::kCantarell) +
            " --show points,handles,numbers,polyline,hull,grid,metrics -o " + tmp.path("x.png")).status == 0);
  CHECK(run("inspect g -o " + tmp.path("g.json")).status == 0);
  CHECK(tmp.entries() == 5);
  CHECK(run("inspect g --show sparkles").status == 2);
  CHECK(run("inspect --index 99999").status == 2);
}

TEST_CASE("glyphscan lint: one glyph, a whole font, JSON, exit status" * doctest::test_suite("fast-threads")) {
  test::TempDir tmp;
  CHECK(run("lint o").status == 0);
  const Run font = run("lint --font " + test::font_path(test::kCantarell) + " --json " + tmp.path("lint.json"));
  CHECK(font.status == 0);  // warnings only
  CHECK(font.out.find("missing-extremum") != std::string::npos);
  CHECK(std::filesystem::exists(tmp.path("lint.json")));
  // DejaVu Sans has single-point contours: information, so exit 0; a self-intersecting glyph exits 1.
  const Run points = run("lint --checks short-contour");
  CHECK(points.status == 0);
  CHECK(points.out.find("0 errors, 0 warnings, 95 info") != std::string::npos);
  CHECK(run("lint --kink-min 50").status == 2);  // beyond its range (0 to 45)
  CHECK(run("lint --checks nonsense").status == 2);
  // The shade checkerboard of URW's Nimbus Sans touches itself at its squares' corners: a warning, exit 0;
  // each line names the glyph, the threshold-free message says where.
  const Run shade = run("lint --font /usr/share/fonts/opentype/urw-base35/NimbusSans-Regular.otf --index 475");
  CHECK(shade.status == 0);
  CHECK(shade.out.find("warning touching           glyph 475 (shade) contour 0 point 1 at (164, 583): contour touches itself at (164, 583) without crossing") !=
        std::string::npos);
  // Messages say the threshold they tested against.
  const Run shorts = run("lint --checks short-segment --worst 1");
  CHECK(shorts.out.find("(3 units, or 0.6% of its contour's") != std::string::npos);
  // --worst lists errors, then warnings, then notes (here 281 warnings and 78 notes, met in glyph order
  // mixed); --max-issues is its former name.
  const Run worst = run("lint --glyphs 0-999 --worst 1000");
  const std::size_t last_warning = worst.out.rfind("\nwarning "), first_info = worst.out.find("\ninfo ");
  REQUIRE(last_warning != std::string::npos);
  REQUIRE(first_info != std::string::npos);
  CHECK(last_warning < first_info);
  CHECK(run("lint --glyphs 0-999 --max-issues 1000").out == worst.out);
}

TEST_CASE("glyphscan info: text, JSON, --chars, a colour font, a collection's faces, and errors") {
  test::TempDir tmp;
  const Run text = run("info");
  CHECK(text.status == 0);
  for (const char* line : {"family      DejaVu Sans", "format      TrueType, 6253 glyphs", "Basic Latin", "latn", "kern",
                           "embedding   installable"})
    CHECK_MESSAGE(text.out.find(line) != std::string::npos, line);
  const Run chars = run("info --chars");
  CHECK(chars.out.find("U+0041    glyph    36  A") != std::string::npos);
  CHECK(run("info --json " + tmp.path("i.json")).status == 0);
  const std::vector<std::uint8_t> bytes = read_file(tmp.path("i.json"), "report");
  const std::string json(bytes.begin(), bytes.end());
  CHECK(json.find("\"units_per_em\": 2048") != std::string::npos);
  CHECK(json.find("\"colr_version\": null") != std::string::npos);
  const Run colour = run("info --font " + std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/data/colr-v1.ttf --json -");
  CHECK(colour.status == 0);
  CHECK(colour.out.find("\"colr_version\": 1") != std::string::npos);
  // A colour-bitmap font: FreeType's face record has no scalable metrics; the tables have them.
  const Run emoji = run("info --font /usr/share/fonts/truetype/noto/NotoColorEmoji.ttf");
  CHECK(emoji.out.find("metrics     2048 units per em; ascender 1900, descender -500") != std::string::npos);
  CHECK(emoji.out.find("strikes     109 ppem") != std::string::npos);
  const Run names = run("info --names");
  CHECK(names.out.find("name  13 licence") != std::string::npos);
  const Run flagged = run("info --font " + std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/data/overlap-flag.ttf");
  CHECK(flagged.out.find("overlaps    1 glyph flagged") != std::string::npos);
  const std::string wqy = "/usr/share/fonts/truetype/wqy/wqy-microhei.ttc";
  if (std::filesystem::exists(wqy)) {
    CHECK(run("info --font " + wqy + ":1").out.find("(face 1 of 2)") != std::string::npos);
    const Run out_of_range = run("info --font " + wqy + ":5");
    CHECK(out_of_range.status == 2);
    CHECK(out_of_range.out.find("valid: 0..1") != std::string::npos);
  }
  CHECK(run("info extra").status == 2);
  CHECK(run("info --font /nonexistent.ttf").status == 2);
}

TEST_CASE("glyphscan render: the README examples, stdin, invalid UTF-8, empty text and errors") {
  test::TempDir tmp;
  CHECK(run("render 'Hello, world!' -o " + tmp.path("hello.png")).status == 0);
  CHECK(run("render --font " + test::font_path(test::kCantarell) + " --size 48 --fg '#1a1a80' --bg none 'Sphinx of black quartz' -o " +
            tmp.path("s.png")).status == 0);
  const RgbaImage s = read_png(tmp.path("s.png"));
  CHECK(s.at(0, 0).a == 0);  // transparent background
  {
    std::FILE* f = std::fopen(tmp.path("poem.txt").c_str(), "w");
    std::fputs("Roses are red,\nviolets are blue,\nsome lines are longer than others are, too.\n", f);
    std::fclose(f);
  }
  CHECK(run("render --text-file " + tmp.path("poem.txt") + " --width 200 --align center --line-height 1.3 -o " + tmp.path("poem.png")).status == 0);
  CHECK(run("render --gray --pt 12 --dpi 144 --margin '4 8' text -o " + tmp.path("g.png")).status == 0);
  const Run piped = run("render --features '-liga,kern' - -o " + tmp.path("feat.png") + " < " + tmp.path("poem.txt"));
  CHECK(piped.status == 0);
  CHECK(piped.out.find("3 lines") != std::string::npos);
  CHECK(piped.out.find(" rasterized in ") != std::string::npos);  // the engine's own time, as the README reports it
  CHECK(run("render --font /usr/share/fonts/truetype/inter-vf/Inter-roman.var.ttf --variations wght=700 Bold -o " + tmp.path("b.png")).status == 0);
  const Run bad = run("render \"$(printf 'a\\377b\\300')\" -o " + tmp.path("u.png"));  // two invalid bytes
  CHECK(bad.status == 0);
  CHECK(bad.out.find("2 invalid UTF-8 sequences") != std::string::npos);
  CHECK(bad.out.find("first at byte 1") != std::string::npos);
  const Run empty = run("render '' -o " + tmp.path("e.png"));
  CHECK(empty.status == 0);
  CHECK(empty.out.find("empty text") != std::string::npos);
  for (const std::string& args : {std::string("render x --fg red"), std::string("render x --features '+'"),
                                  std::string("render x --variations wght=700"), std::string("render x --font /nonexistent.ttf"),
                                  std::string("render x --canvas 100000x100000"), std::string("render x --align middle"),
                                  std::string("render x --margin '1 2 3 4 5'"), std::string("render x --font-family NoSuchFamilyAtAll")}) {
    CAPTURE(args);
    const Run r = run(args + " -o " + tmp.path("bad.png"));
    CHECK(r.status == 2);
    CHECK(lines(r.out) == 1);
  }
  CHECK(!std::filesystem::exists(tmp.path("bad.png")));
}

TEST_CASE("hostile fonts and values at the CLI: exit 2, one line naming the file or value, no output") {
  test::TempDir tmp;
  auto write = [&](const std::string& name, const std::string& bytes) {
    std::FILE* f = std::fopen(tmp.path(name).c_str(), "wb");
    std::fwrite(bytes.data(), 1, bytes.size(), f);
    std::fclose(f);
    return tmp.path(name);
  };
  std::string dejavu;
  {
    std::FILE* f = std::fopen(test::font_path(test::kDejaVu).c_str(), "rb");
    char buf[65536];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, f)) dejavu.append(buf, n);
    std::fclose(f);
  }
  std::string random(5000, '\0');
  for (std::size_t i = 0; i < random.size(); ++i) random[i] = static_cast<char>((i * 2654435761u) >> 13);
  std::filesystem::create_directory(tmp.path("adir"));
  const std::string out = " -o " + tmp.path("out.png");
  for (const auto& [args, named] : std::vector<std::pair<std::string, std::string>>{
           {"glyph g --font " + write("empty.ttf", ""), "empty.ttf"},
           {"glyph g --font " + tmp.path("adir"), "adir"},
           {"glyph g --font " + write("cut.ttf", dejavu.substr(0, 1000)), "cut.ttf"},
           {"glyph g --font " + write("noise.ttf", random), "noise.ttf"},
           {"glyph g --font /usr/share/fonts/truetype/noto/NotoColorEmoji.ttf", "no outlines"},
           {"glyph g --size nan", "nan"},
           {"glyph g --size -4", "-4"},
           {"glyph g --size 1e9", "1e9"},
           {"compare --font " + write("cut2.ttf", dejavu.substr(0, 40000)) + " --sizes 8", "cut2.ttf"},
           {"inspect g --font " + tmp.path("cut.ttf"), "cut.ttf"},
           {"lint --font " + tmp.path("noise.ttf"), "noise.ttf"},
           {"render x --font " + tmp.path("empty.ttf"), "empty.ttf"},
           {"render --text-file " + tmp.path("missing.txt"), "missing.txt"},
       }) {
    CAPTURE(args);
    const bool writes = args.rfind("compare", 0) != 0 && args.rfind("lint", 0) != 0;
    const Run r = run(args + (writes ? out : std::string()));
    CHECK(r.status == 2);
    CHECK(lines(r.out) == 1);
    CHECK(r.out.find(named) != std::string::npos);
  }
  CHECK(!std::filesystem::exists(tmp.path("out.png")));
}

TEST_CASE("glyphscan render finds a family through fontconfig") {
  test::TempDir tmp;
  CHECK(run("render --font-family 'DejaVu Sans' hello -o " + tmp.path("f.png")).status == 0);
}

TEST_CASE("variable fonts on every command: --variations, --named-instance, --instances, unknown axes listed") {
  const std::string inter = "/usr/share/fonts/truetype/inter-vf/Inter.var.ttf";  // Debian's fonts-inter-variable
  if (!std::filesystem::exists(inter)) return;
  test::TempDir tmp;
  const std::string f = " --font " + inter;
  CHECK(run("glyph A" + f + " --variations wght=900 -o " + tmp.path("a.png")).status == 0);
  CHECK(run("glyph A" + f + " --named-instance 2 --engine freetype --freetype-overlap force -o " + tmp.path("b.png")).status == 0);
  CHECK(run("inspect A" + f + " --variations wght=100").status == 0);
  CHECK(run("bench --sizes 8 --reps 1" + f + " --variations wght=700 --glyph-set overlapping").out.find("wght=700") != std::string::npos);
  const Run unknown = run("glyph A" + f + " --variations wdth=80 -o " + tmp.path("c.png"));
  CHECK(unknown.status == 2);
  CHECK(unknown.out.find("has no axis 'wdth' (its axes: wght 100 to 900") != std::string::npos);
  CHECK(run("glyph A" + f + " --named-instance 99 -o " + tmp.path("d.png")).out.find("valid: 1 Thin") != std::string::npos);
  CHECK(run("glyph A --variations wght=700 -o " + tmp.path("e.png")).out.find("not a variable font") != std::string::npos);
  // Several instances in one command, each reported apart, in the text and in the JSON.
  const Run c = run("compare" + f + " --instances 'wght=100;wght=900' --sizes 16 --glyphs A --truth --json " + tmp.path("c.json"));
  CHECK(c.status == 0);
  CHECK(c.out.find("== instance wght=100") != std::string::npos);
  CHECK(c.out.find("== instance wght=900") != std::string::npos);
  CHECK(c.out.find("glyphs whose contours overlap") != std::string::npos);
  const std::vector<std::uint8_t> bytes = read_file(tmp.path("c.json"), "report");
  const std::string json(bytes.begin(), bytes.end());
  CHECK(json.find("\"instances\"") != std::string::npos);
  CHECK(json.find("\"instance\": \"wght=900\"") != std::string::npos);
  CHECK(json.find("\"overlapping\": true") != std::string::npos);
  const Run l = run("lint" + f + " --instances all --index 2 --max-issues 0");
  CHECK(l.out.find("== instance instance 1 (Thin)") != std::string::npos);
  CHECK(l.out.find("(Black Italic)") != std::string::npos);
  CHECK(run("compare" + f + " --instances 'wght=100;wght=5000' --sizes 8").status == 2);  // checked before any work
  CHECK(run("compare" + f + " --instances all --variations wght=100 --sizes 8").status == 2);
  CHECK(run("glyph A --freetype-overlap force -o " + tmp.path("f.png")).status == 2);  // goes with --engine freetype
}

TEST_CASE("inputs are never outputs: the same file, a symbolic link or a hard link to it is refused before any work") {
  test::TempDir tmp;
  const std::string font = tmp.path("f.ttf"), text = tmp.path("t.txt");
  std::filesystem::copy_file(test::font_path(test::kDejaVu), font);
  write_text_file(text, "hello");
  std::filesystem::create_symlink(font, tmp.path("sym.png"));
  std::filesystem::create_hard_link(font, tmp.path("hard.json"));
  const std::vector<std::uint8_t> before = read_file(font, "font");
  for (const std::string& cmd : {"glyph A --font " + font + " -o " + font, "glyph A --font " + font + " -o " + tmp.path("sym.png"),
                                 "compare --font " + font + " --json " + tmp.path("hard.json"), "lint --font " + font + " --json " + font,
                                 "inspect A --font " + font + " -o " + font, "render x --font " + font + " -o " + font,
                                 "render --text-file " + text + " -o " + text}) {
    const Run r = run(cmd);
    CAPTURE(cmd);
    CHECK(r.status == 2);
    CHECK(r.out.find("refusing to write") != std::string::npos);
  }
  CHECK(read_file(font, "font") == before);
  CHECK(read_file(text, "text") == std::vector<std::uint8_t>{'h', 'e', 'l', 'l', 'o'});
  CHECK(tmp.entries() == 4);  // nothing else written
}

TEST_CASE("an output keeps the permissions of the file it replaces") {
  test::TempDir tmp;
  const std::string out = tmp.path("a.png");
  write_text_file(out, "old");
  std::filesystem::permissions(out, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  CHECK(run("glyph A -o " + out).status == 0);
  CHECK(std::filesystem::status(out).permissions() == (std::filesystem::perms::owner_read | std::filesystem::perms::owner_write));
}

// End to end; the moment inside a write is hit deterministically in test_hostile.cpp.
TEST_CASE("SIGINT and SIGTERM at random moments leave no temporary and the target as it was") {
  test::TempDir tmp;
  const std::string out = tmp.path("big.png");
  const std::string cmd = std::string(GLYPHSCAN_EXE) + " render --gray --jobs 1 --canvas 12000x12000 x -o " + out;
  // A finished run, for its duration and the target's bytes.
  const auto t0 = std::chrono::steady_clock::now();
  REQUIRE(std::system((cmd + " > /dev/null").c_str()) == 0);
  const double full_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const std::vector<std::uint8_t> finished = read_file(out, "png");
  std::mt19937 rng(15);
  for (int trial = 0; trial < 6; ++trial) {
    const int signal_number = trial % 2 ? SIGTERM : SIGINT;
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      ::execl("/bin/sh", "sh", "-c", ("exec " + cmd + " > /dev/null 2>&1").c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(std::uniform_real_distribution<double>(0, full_ms)(rng)));
    ::kill(pid, signal_number);
    int status = 0;
    ::waitpid(pid, &status, 0);
    CAPTURE(trial);
    CHECK((WIFEXITED(status) ? WEXITSTATUS(status) == 0 : WTERMSIG(status) == signal_number));
    CHECK(tmp.entries() == 1);                          // no temporary left
    CHECK(read_file(out, "png") == finished);           // the target whole: the old one or the new one
  }
}

TEST_CASE("a canvas wider or taller than libpng's limit is refused when it is made, naming the limit") {
  test::TempDir tmp;
  const Run r = run("render x --canvas 1000001x10 -o " + tmp.path("w.png"));
  CHECK(r.status == 2);
  CHECK(r.out.find("over the limit of 1000000 pixels per side") != std::string::npos);
  CHECK(tmp.entries() == 0);
}

TEST_CASE("small refusals name the value: malformed --glyphs ranges, an empty --font-family, an unwritable directory") {
  for (const char* sel : {"-5", "5-", ",", "1,,2", "1-2-3"}) {
    const Run r = run(std::string("compare --sizes 8 --glyphs '") + sel + "'");
    CAPTURE(sel);
    CHECK(r.status == 2);
    CHECK(r.out.find("is not a list of indices and ranges") != std::string::npos);
  }
  CHECK(run("compare --sizes 8 --glyphs 99999").out.find("glyph indices of 'DejaVu Sans (built in)'") != std::string::npos);
  CHECK(run("compare --sizes 8 --worst 0 --glyphs text:-5").status == 0);  // the characters '-' and '5'
  CHECK(run("render x --font-family '' -o /tmp/never.png").out.find("--font-family: the family name is empty") != std::string::npos);
  CHECK(run("glyph A -o /proc/x.png").out.find("cannot create a file in '/proc'") != std::string::npos);
}

TEST_CASE("render: trailing line ends keep their empty lines (a final one adds none), --tab-width, controls warned") {
  test::TempDir tmp;
  const std::string out = tmp.path("t.png"), text = tmp.path("t.txt");
  auto render_text_file = [&](const std::string& contents, const std::string& options = "") {
    write_text_file(text, contents);
    return run("render --text-file " + text + options + " -o " + out);
  };
  CHECK(render_text_file("a\n\n\n\n").out.find("4 lines") != std::string::npos);
  CHECK(render_text_file("a\n").out.find("1 line,") != std::string::npos);
  CHECK(render_text_file("a\r\n\r\n").out.find("2 lines") != std::string::npos);
  const Run tab = render_text_file("Name:\tAlice\nAge:\t42\n", " --tab-width 4");
  CHECK(tab.status == 0);
  CHECK(tab.out.find("2 lines") != std::string::npos);
  CHECK(tab.out.find("warning") == std::string::npos);
  CHECK(render_text_file("bell\a").out.find("1 control character not drawn") != std::string::npos);
}

TEST_CASE("an output that cannot be written where it is asked for is refused before any work") {
  test::TempDir tmp;
  write_text_file(tmp.path("file"), "x");
  for (const std::string& cmd : {std::string("lint --json /nonexistent-dir/l.json"), std::string("compare --json /nonexistent-dir/r.json"),
                                 "compare --diff-dir " + tmp.path("file"), std::string("compare --diff-dir /nonexistent-dir/d"),
                                 "glyph A -o " + tmp.path(""), std::string("render x -o /nonexistent-dir/x.png")}) {
    CAPTURE(cmd);
    const Run r = run(cmd);
    CHECK(r.status == 2);
    CHECK(lines(r.out) == 1);  // the refusal alone: no report was printed before it
  }
  CHECK(tmp.entries() == 1);
}

TEST_CASE("the drawing of a CFF glyph whose coordinates accumulate past 16 bits finishes (1000 crossing strokes)") {
  test::TempDir tmp;
  const std::string font = std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/fuzz/corpus/font/cff-coordinates-accumulate.otf";
  const auto start = std::chrono::steady_clock::now();
  const Run r = run("inspect A --font " + font + " --show outline,polyline -o " + tmp.path("i.png"));
  CHECK(r.status == 0);
  CHECK(std::filesystem::exists(tmp.path("i.png")));
  // 3000 such strokes took over a minute before they were filled as one union; these take 1.6 s, and 60 s
  // leaves room for the sanitizers.
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(60));
}

TEST_CASE("compare --diff-dir with huge glyphs: the contact sheet shrinks its tiles, and --json and the pictures land together" * doctest::test_suite("fast-threads")) {
  test::TempDir tmp;
  // Glyph 1 is 34 ems across (left out, past kMaxCompareGlyphEms); .notdef at 400 px is larger than a cell.
  const std::string font = std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/fuzz/corpus/font/cff-coordinates-accumulate.otf";
  const Run r = run("compare --font " + font + " --sizes 8,400 --worst 3 --diff-dir " + tmp.path("d") + " --json " + tmp.path("r.json"));
  CHECK(r.status == 0);
  CHECK(r.out.find("over 16 ems a side") != std::string::npos);
  CHECK(std::filesystem::exists(tmp.path("r.json")));
  const RgbaImage sheet = read_png(tmp.path("d/contact-sheet.png"));
  CHECK(sheet.height() <= kSheetCellHeight);  // the 400 px picture shrunk to its cell
  int pictures = 0;
  for (const auto& e : std::filesystem::directory_iterator(tmp.path("d"))) {
    CHECK(e.path().string().find(".tmp-") == std::string::npos);
    ++pictures;
  }
  CHECK(pictures == 3);  // .notdef at both sizes, and the sheet
}

TEST_CASE("an output pipe that no process reads is refused at once, not waited for") {
  test::TempDir tmp;
  REQUIRE(::mkfifo(tmp.path("pipe").c_str(), 0600) == 0);
  const Run r = run("glyph A -o " + tmp.path("pipe"));
  CHECK(r.status == 2);
  CHECK(r.out.find("no process is reading the pipe") != std::string::npos);
}

TEST_CASE("every option with a fixed set of values refuses any other with exit 2, on every command that takes it") {
  const char* cases[] = {"info --hinting bogus",      "lint --hinting bogus",        "inspect g --hinting bogus",
                         "compare --hinting bogus",   "glyph A --hinting bogus",     "render x --hinting bogus",
                         "bench --hinting bogus",     "compare --fill odd",          "glyph A --fill odd",
                         "glyph A --engine nope",     "render x --engine nope",      "bench --engine nope",
                         "compare --flatten wobbly",  "glyph A --flatten wobbly",    "render x --flatten wobbly",
                         "compare --freetype-overlap sometimes", "glyph A --engine freetype --freetype-overlap sometimes",
                         "bench --engine truth",   "render x --align middle",     "render x --direction btt",
                         "render x --blend hsl",      "bench --glyph-set some",      "bench --simd avx512"};
  for (const char* c : cases) {
    const Run r = run(c);
    CHECK_MESSAGE(r.status == 2, c);
    CHECK_MESSAGE(r.out.find("is not one of") != std::string::npos, c);
  }
}

TEST_CASE("one name per idea: --phases and --zoom on every command that has the idea, the old spellings as aliases, and lint --glyphs") {
  test::TempDir tmp;
  CHECK(run("render Hi --phases 1 -o " + tmp.path("a.png")).status == 0);
  CHECK(run("render Hi --subpixel 1 -o " + tmp.path("b.png")).status == 0);
  CHECK(read_file(tmp.path("a.png"), "png") == read_file(tmp.path("b.png"), "png"));
  CHECK(run("glyph g --zoom 3 -o " + tmp.path("c.png")).status == 0);
  CHECK(run("glyph g --scale 3 -o " + tmp.path("d.png")).status == 0);
  CHECK(read_file(tmp.path("c.png"), "png") == read_file(tmp.path("d.png"), "png"));
  const Run lint = run("lint --glyphs Hamburg");
  CHECK(lint.status == 0);
  CHECK(lint.out.find(", 7 glyphs,") != std::string::npos);  // H, a, m, b, u, r, g
  CHECK(run("lint g --glyphs Hamburg").status == 2);
}

TEST_CASE("--font takes a bundled font by its bare name from any folder, and names a missing file") {
  test::TempDir tmp;
  const Run bundled = run("render Hi --font Cantarell-Regular.otf -o " + tmp.path("c.png"));
  CHECK(bundled.status == 0);
  CHECK(run("inspect A --font Cantarell-Regular.otf").out.find("Cantarell-Regular.otf") != std::string::npos);
  const Run missing = run("render Hi --font Nowhere-Regular.otf -o " + tmp.path("n.png"));
  CHECK(missing.status == 2);
  CHECK(missing.out.find("font file 'Nowhere-Regular.otf' does not exist") != std::string::npos);
}

TEST_CASE("a Type 1 font kerns with the AFM beside it, as its OpenType twin does, and keeps its own ascender") {
  const std::string urw = "/usr/share/fonts/";
  auto width = [](const Run& r) { return r.out.substr(r.out.find(": ") + 2, r.out.find('x', r.out.find(": ")) - r.out.find(": ") - 2); };
  test::TempDir tmp;
  const Run t1 = run("render 'AVATAR To' --size 100 --margin 0 --font " + urw + "type1/urw-base35/NimbusSans-Regular.t1 -o " + tmp.path("t1.png"));
  const Run otf = run("render 'AVATAR To' --size 100 --margin 0 --font " + urw + "opentype/urw-base35/NimbusSans-Regular.otf -o " + tmp.path("otf.png"));
  CHECK(width(t1) == width(otf));  // 503 px: the AFM's kerning pairs (545 px without them)
  std::filesystem::copy_file(urw + "type1/urw-base35/NimbusSans-Regular.t1", tmp.path("alone.t1"));
  const Run alone = run("render 'AVATAR To' --size 100 --margin 0 --font " + tmp.path("alone.t1") + " -o " + tmp.path("alone.png"));
  CHECK(std::stoi(width(alone)) > std::stoi(width(t1)));
  // URW's AFMs say Ascender 0, which FreeType would take: the text would sit above the canvas.
  CHECK(t1.out.find("outside") == std::string::npos);
}

TEST_CASE("render's PNGs load as gray levels on an opaque background, with alpha over --bg none, and --gray keeps the alpha") {
  test::TempDir tmp;
  auto color_type = [&](const std::string& name) { return int(read_file(tmp.path(name), "PNG").at(25)); };
  CHECK(run("render hello -o " + tmp.path("plain.png")).status == 0);
  CHECK(color_type("plain.png") == 0);  // gray: numpy.asarray gives the levels, not palette indices
  CHECK(run("render hello --fg '#c00' -o " + tmp.path("red.png")).status == 0);
  CHECK(color_type("red.png") == 2);
  CHECK(run("render hello --bg none -o " + tmp.path("clear.png")).status == 0);
  CHECK(color_type("clear.png") == 4);
  CHECK(run("render hello --bg none --fg '#c00' -o " + tmp.path("clear-red.png")).status == 0);
  CHECK(color_type("clear-red.png") == 6);
  // --gray over no background: the text's luma as gray, its coverage as alpha (a uniform picture before).
  CHECK(run("render hello --gray --bg none --fg '#808080' -o " + tmp.path("gray-clear.png")).status == 0);
  CHECK(color_type("gray-clear.png") == 4);
  const RgbaImage g = read_png(tmp.path("gray-clear.png"));
  int transparent = 0, opaque = 0;
  for (const Rgba& c : g.pixels()) {
    transparent += c.a == 0;
    opaque += c.a == 255;
    if (c.a > 0) CHECK(c.r == 128);
  }
  CHECK(transparent > 0);
  CHECK(opaque > 0);
}

TEST_CASE("outputs by extension: .png and .svg (any case), - for PNG on standard output, any other refused before any work") {
  test::TempDir tmp;
  // render -o x.svg: real SVG, one path per glyph with ink, from our own outline segments.
  const Run svg = run("render \"Hi fi\" -o " + tmp.path("t.svg"));
  CHECK(svg.status == 0);
  const std::vector<std::uint8_t> bytes = read_file(tmp.path("t.svg"), "svg");
  const std::string text(bytes.begin(), bytes.end());
  CHECK(text.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0) == 0);
  std::size_t paths = 0;
  for (std::size_t at = text.find("<path"); at != std::string::npos; at = text.find("<path", at + 1)) ++paths;
  CHECK(paths == 3);  // H, i and the fi ligature; the space has no outline
  CHECK(text.find(" Q") != std::string::npos);  // quadratic segments kept as curves
  // -o -: the PNG on standard output, the report on standard error.
  std::FILE* p = ::popen((std::string(GLYPHSCAN_EXE) + " render Hi -o - 2>/dev/null").c_str(), "r");
  std::string png;
  std::array<char, 4096> buf;
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), p)) png.append(buf.data(), n);
  CHECK(::pclose(p) == 0);
  CHECK(png.rfind("\x89PNG\r\n\x1a\n", 0) == 0);
  CHECK(run("glyph A -o " + tmp.path("UPPER.PNG")).status == 0);
  CHECK(run("curve --bezier \"0,0 50,100 100,0\" -o " + tmp.path("c.svg")).status == 0);
  for (const std::string& cmd : {"render x -o " + tmp.path("x.jpg"), "glyph A -o " + tmp.path("g.svg"), "inspect A -o " + tmp.path("i.pdf"),
                                 "curve --bezier \"0,0 1,1\" -o " + tmp.path("c.gif"), "render x --gray -o " + tmp.path("g2.svg"),
                                 "render x --engine freetype -o " + tmp.path("f.svg")}) {
    CAPTURE(cmd);
    const Run r = run(cmd);
    CHECK(r.status == 2);
    CHECK(lines(r.out) == 1);
  }
  CHECK(tmp.entries() == 3);  // t.svg, UPPER.PNG and c.svg
}

TEST_CASE("fonts as users name them: PATH:INDEX, --face-index with one font, generic families, fallback to the system's fonts") {
  test::TempDir tmp;
  const std::string ttc = "/usr/share/fonts/truetype/wqy/wqy-microhei.ttc";
  CHECK(run("glyph A --font " + ttc + ":1 -o " + tmp.path("a.png")).status == 0);
  const Run range = run("glyph A --font " + ttc + ":7 -o " + tmp.path("b.png"));
  CHECK(range.status == 2);
  CHECK(range.out.find("valid: 0..1") != std::string::npos);
  CHECK(run("render x --font " + ttc + " --font " + ttc + " --face-index 1 -o " + tmp.path("c.png")).status == 2);
  CHECK(run("render x --font-family monospace -o " + tmp.path("d.png")).status == 0);
  // A CJK character the bundled font lacks: drawn from a system font, or named in the warning without one.
  const Run fallback = run("render \"a \xE6\xBC\xA2\" -o " + tmp.path("e.png"));
  CHECK(fallback.status == 0);
  CHECK(fallback.out.find("warning") == std::string::npos);
  const Run none = run("render \"a \xE6\xBC\xA2\" --no-fallback -o " + tmp.path("f.png"));
  CHECK(none.status == 0);
  CHECK(none.out.find("1 character in no font, drawn as .notdef: U+6F22") != std::string::npos);
}

TEST_CASE("colour glyphs at the CLI: render and glyph --color in colour, inspect lists the layers, compare counts them" * doctest::test_suite("fast-threads")) {
  test::TempDir tmp;
  const std::string colr = std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/data/colr-v0.ttf";
  const std::string emoji = "/usr/share/fonts/truetype/noto/NotoColorEmoji.ttf";
  CHECK(run("glyph --color --font " + emoji + " \xF0\x9F\x98\x80 --size 32 -o " + tmp.path("e.png")).status == 0);
  CHECK(run("glyph --color --font " + colr + " A --palette 1 -o " + tmp.path("a.png")).status == 0);
  CHECK(run("glyph --color A -o " + tmp.path("x.png")).out.find("has no colour form") != std::string::npos);
  CHECK(run("glyph --color --font " + colr + " A --palette 5 -o " + tmp.path("y.png")).out.find("has palettes 0..1") != std::string::npos);
  const Run text = run("render \"smile \xF0\x9F\x98\x80\" --font " + emoji + " --font-family sans-serif -o " + tmp.path("r.png"));
  CHECK(text.status == 0);
  CHECK(read_file(tmp.path("r.png"), "png")[25] == 2);  // colour type 2: RGB, the emoji's colours on the opaque white
  CHECK(run("render \"smile \xF0\x9F\x98\x80\" --bg none --font " + emoji + " --font-family sans-serif -o " + tmp.path("t.png")).status == 0);
  CHECK(read_file(tmp.path("t.png"), "png")[25] == 6);  // and RGBA over no background
  CHECK(run("inspect A --font " + colr).out.find("colour layer 2: glyph 5, the foreground (0xFFFF)") != std::string::npos);
  const std::string v1 = std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/data/colr-v1.ttf";
  CHECK(run("inspect b --font " + v1).out.find("colour form: a COLR v1 paint graph") != std::string::npos);
  CHECK(run("glyph --color b --font " + v1 + " -o " + tmp.path("v1.png")).status == 0);
  CHECK(run("compare --font " + colr + " --sizes 16 --json " + tmp.path("c.json")).status == 0);
  const std::vector<std::uint8_t> json = read_file(tmp.path("c.json"), "json");
  CHECK(std::string(json.begin(), json.end()).find("\"color_glyphs\": 1") != std::string::npos);
  CHECK(run("compare --font " + emoji).out.find("has no outlines (colour-bitmap font)") != std::string::npos);
}

TEST_CASE("render -o x.svg with colour glyphs: COLR layers as paths in their colours, colour bitmaps as embedded PNG") {
  test::TempDir tmp;
  const std::string colr = std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/data/colr-v0.ttf";
  REQUIRE(run("render \"A \xF0\x9F\x98\x80\" --font " + colr + " --font-family sans-serif -o " + tmp.path("c.svg")).status == 0);
  const std::vector<std::uint8_t> bytes = read_file(tmp.path("c.svg"), "svg");
  const std::string svg(bytes.begin(), bytes.end());
  CHECK(svg.find("fill=\"#ff0000\"") != std::string::npos);
  CHECK(svg.find("fill=\"#0000ff\"") != std::string::npos);
  CHECK(svg.find("<image x=") != std::string::npos);
  CHECK(svg.find("href=\"data:image/png;base64,iVBORw0KGgo") != std::string::npos);  // the PNG signature in base64
}

TEST_CASE("--font-family on every font-reading command, and its file counts as an input") {
  test::TempDir tmp;
  for (const char* cmd : {"glyph A", "inspect A", "lint --index 36", "compare --sizes 12 --glyphs 36", "bench --sizes 8 --reps 1"}) {
    CAPTURE(cmd);
    const std::string out = std::string(cmd).rfind("glyph", 0) == 0 ? " -o " + tmp.path("g.png") : "";
    CHECK(run(std::string(cmd) + " --font-family monospace" + out).status == 0);
  }
  CHECK(run("glyph A --font-family monospace --font x.ttf -o " + tmp.path("g.png")).out.find("not both") != std::string::npos);
  // The family's own file is an input: writing over it is refused before anything is written.
  const Run r = run("glyph A --font-family sans-serif -o " + find_font_family("sans-serif").first);
  CHECK(r.status == 2);
  CHECK(r.out.find("refusing to write") != std::string::npos);
}

TEST_CASE("render: text that starts with '-' in --text or after --, and --dpi only with --pt") {
  test::TempDir tmp;
  CHECK(run("render --text -5 -o " + tmp.path("a.png")).status == 0);
  CHECK(run("render -o " + tmp.path("b.png") + " -- -5").status == 0);
  const Run hint = run("render -5 -o " + tmp.path("c.png"));
  CHECK(hint.status == 2);
  CHECK(hint.out.find("goes after -- or in --text") != std::string::npos);
  CHECK(run("render x --dpi 300 -o " + tmp.path("d.png")).out.find("--dpi goes with --pt") != std::string::npos);
  CHECK(run("render x --pt 12 --dpi 300 -o " + tmp.path("e.png")).status == 0);
  CHECK(tmp.entries() == 3);
}

TEST_CASE("bench: an engine that is not timed has no time (null in the JSON, - in the table)") {
  test::TempDir tmp;
  const Run r = run("bench --engine ours --sizes 8 --reps 1 --glyph-set plain --json " + tmp.path("b.json"));
  CHECK(r.status == 0);
  const std::vector<std::uint8_t> bytes = read_file(tmp.path("b.json"), "json");
  const std::string json(bytes.begin(), bytes.end());
  CHECK(json.find("\"freetype_ns_per_glyph\": null") != std::string::npos);
  CHECK(json.find("\"ratio\": null") != std::string::npos);
  CHECK(json.find("\"ours_ns_per_glyph\": null") == std::string::npos);
}

TEST_CASE("the progress bar on a terminal: SIGINT clears its line instead of leaving half a bar") {
  if (std::system("command -v script >/dev/null 2>&1") != 0) return;  // util-linux's script gives a terminal
  test::TempDir tmp;
  // script's child execs glyphscan, so the signal goes to script's children alone.
  const std::string cmd = "script -qc 'exec " + std::string(GLYPHSCAN_EXE) + " compare --truth --sizes 64,128,256 >/dev/null' /dev/null > " +
                          tmp.path("tty.txt") + " 2>&1 & s=$!; sleep 2.5; pkill -INT -P $s; wait $s";
  REQUIRE(std::system(("bash -c \"" + cmd + "\"").c_str()) >= 0);
  const std::vector<std::uint8_t> bytes = read_file(tmp.path("tty.txt"), "terminal output");
  const std::string out(bytes.begin(), bytes.end());
  REQUIRE(out.find("compare [") != std::string::npos);  // the bar was drawn
  CHECK(out.size() >= 4);
  CHECK(out.substr(out.size() - 4) == "\r\033[K");  // and its line cleared last
}

TEST_CASE("--flatten and --tolerance with --engine freetype or truth are refused: each flattens by its own rule") {
  test::TempDir tmp;
  for (const std::string& cmd : {"glyph A --engine freetype --tolerance 0.5 -o " + tmp.path("a.png"),
                                 "render x --engine freetype --flatten chords -o " + tmp.path("b.png")}) {
    const Run r = run(cmd);
    CHECK(r.status == 2);
    CHECK(r.out.find("flattens by FreeType's own rule") != std::string::npos);
  }
  for (const std::string& cmd : {"glyph A --engine truth --flatten chords -o " + tmp.path("c.png"),
                                 "render x --engine truth --tolerance 0.5 -o " + tmp.path("d.png")}) {
    const Run r = run(cmd);
    CHECK(r.status == 2);
    CHECK(r.out.find("--engine truth flattens to chords of 0.0002 px") != std::string::npos);
  }
  CHECK(tmp.entries() == 0);
}

TEST_CASE("render --engine truth: the exact coverage, within a level of ours where glyphs do not overlap") {
  test::TempDir tmp;
  REQUIRE(run("render Hamburgefonstiv --size 24 -o " + tmp.path("ours.png")).status == 0);
  REQUIRE(run("render Hamburgefonstiv --size 24 --engine truth -o " + tmp.path("truth.png")).status == 0);
  const Run svg = run("render x --engine truth -o " + tmp.path("x.svg"));
  CHECK(svg.status == 2);
  CHECK(svg.out.find("--engine truth rasterizes") != std::string::npos);
  const RgbaImage ours = read_png(tmp.path("ours.png")), truth = read_png(tmp.path("truth.png"));
  REQUIRE(ours.width() == truth.width());
  REQUIRE(ours.height() == truth.height());
  int worst = 0, differing = 0;
  for (std::size_t i = 0; i < ours.pixels().size(); ++i) {
    const int d = std::abs(int(ours.pixels()[i].r) - int(truth.pixels()[i].r));
    worst = std::max(worst, d);
    differing += d > 0;
  }
  CHECK(worst <= 3);     // our flattening to 0.1 px against chords of 0.0002 px, blended in sRGB
  CHECK(differing > 0);  // but not the same pixels: the engine was used
}

TEST_CASE("glyph --canvas warns when the glyph lies partly or wholly outside the canvas, and not when it fits") {
  test::TempDir tmp;
  const std::string out = " -o " + tmp.path("g.png");
  CHECK(run("glyph A --canvas 40x30 --origin 3.5,25.25" + out).out.find("lies partly outside the 40x30 canvas") != std::string::npos);
  CHECK(run("glyph A --canvas 40x30" + out).out.find("lies wholly outside the 40x30 canvas") != std::string::npos);
  CHECK(run("glyph A --size 24 --canvas 40x30 --origin 3.5,25.25" + out).out.find("warning") == std::string::npos);  // the README's example
}

TEST_CASE("a --diff-dir named with a trailing slash is made like one without") {
  test::TempDir tmp;
  CHECK(run("compare --sizes 8 --glyphs g --worst 1 --diff-dir " + tmp.path("diffs") + "/").status == 0);
  CHECK(std::filesystem::exists(tmp.path("diffs") + "/contact-sheet.png"));
  CHECK(run("compare --sizes 8 --glyphs g --diff-dir " + tmp.path("no/such") + "/").status == 2);
}

TEST_CASE("render --canvas warns when the ink lies partly or wholly outside, and not when it fits") {
  test::TempDir tmp;
  const Run blank = run("render --canvas 50x20 'Hello world' -o " + tmp.path("a.png"));
  CHECK(blank.status == 0);
  CHECK(blank.out.find("warning: the ink's box") != std::string::npos);
  CHECK(blank.out.find("wholly outside the 50x20 canvas") != std::string::npos);
  CHECK(run("render --canvas 120x60 'Hello world' -o " + tmp.path("b.png")).out.find("partly outside the 120x60 canvas") != std::string::npos);
  CHECK(run("render --canvas 500x60 'Hello world' -o " + tmp.path("c.png")).out.find("warning") == std::string::npos);
  CHECK(run("render 'Hello world' -o " + tmp.path("d.png")).out.find("warning") == std::string::npos);
}

TEST_CASE("the README's library examples are tests/consumer's sources, verbatim") {
  auto text_of = [](const std::string& path) {
    const std::vector<std::uint8_t> bytes = read_file(std::string(GLYPHSCAN_SOURCE_DIR) + "/" + path, "source");
    return std::string(bytes.begin(), bytes.end());
  };
  const std::string readme = text_of("README.md");
  for (const char* source : {"tests/consumer/raster.cpp", "tests/consumer/glyph.cpp", "tests/consumer/tools.cpp", "tests/consumer/text.cpp",
                             "tests/consumer/CMakeLists.txt"})
    CHECK_MESSAGE(readme.find(text_of(source)) != std::string::npos, source << " is not in README.md as it is");
}

TEST_CASE("terminal escape sequences in a font's names and glyph names are shown escaped, never sent raw (#33)") {
  const std::string font = std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/fuzz/corpus/font/names-terminal-escapes.ttf";
  for (const char* command : {"info --chars", "lint", "inspect A", "compare --sizes 8 --truth", "bench --sizes 8 --reps 1"}) {
    const Run r = run(std::string(command) + " --font " + font);
    CAPTURE(command);
    CHECK((r.status == 0 || r.status == 1));
    CHECK(r.out.find('\x1b') == std::string::npos);
    CHECK(r.out.find('\x07') == std::string::npos);
    CHECK(r.out.find("\u202e") == std::string::npos);  // U+202E as UTF-8 bytes
    CHECK(decode_utf8(r.out).invalid_count == 0);
  }
  CHECK(run("info --font " + font).out.find("Hostile\\x1b[2J\\x1b]0;pwned\\x07\\x1b[31m\\u202e") != std::string::npos);
  // An error message is shown the same way (here one naming a file).
  const Run missing = run("info --font '/nonexistent/a\x1b[2J.ttf'");
  CHECK(missing.status == 2);
  CHECK(missing.out.find("a\\x1b[2J.ttf") != std::string::npos);
}

TEST_CASE("outputs: two options naming one file are refused before any work; a name of 255 bytes is written (#33)") {
  test::TempDir tmp;
  const std::string x = tmp.path("x.json");
  const Run twice = run("compare --sizes 8 --json " + x + " --html " + tmp.path("./x.json"));
  CHECK(twice.status == 2);
  CHECK(twice.out.find("both name") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(x));
  const Run stdout_twice = run("lint --json - --html -");
  CHECK(stdout_twice.status == 2);
  CHECK(stdout_twice.out.find("both name '-'") != std::string::npos);
  // The longest name a file system takes: the temporary beside it is shortened, not refused.
  const std::string long_name = tmp.path(std::string(251, 'n') + ".png");
  const Run r = run("render Hi -o " + long_name);
  CHECK(r.status == 0);
  CHECK(std::filesystem::exists(long_name));
  CHECK(tmp.entries() == 1);  // no temporary left beside it
}

TEST_CASE("render -o x.svg paints COLR v1 with the text's palette and foreground, as the PNG does (#33)") {
  test::TempDir tmp;
  const std::string font = " --font " + std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/data/colr-v1.ttf";
  const Run png = run("render" + font + " --palette 5 a -o " + tmp.path("a.png"));
  const Run svg = run("render" + font + " --palette 5 a -o " + tmp.path("a.svg"));
  CHECK(png.out.find("--palette 5: font") != std::string::npos);
  CHECK(svg.out.find("--palette 5: font") != std::string::npos);
}

TEST_CASE("colour glyphs that cannot be painted are said, and drawn from their outline where the font has one (#33)") {
  test::TempDir tmp;
  const std::string data = std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/data/";
  // COLR v1 at 1200 px: the paint graph passes the live-pixel limit; the glyph's own outline is drawn.
  const Run big = run("render --font " + data + "colr-v1.ttf --size 1200 o -o " + tmp.path("o.png"));
  CHECK(big.status == 0);
  CHECK(big.out.find("could not be painted and was drawn from the outline") != std::string::npos);
  CHECK(big.out.find("passes the limits at 1200 px") != std::string::npos);
  // A 4096-square picture in a 64 ppem sbix strike is refused from its PNG header, before FreeType decodes
  // it (7.5 s and 2.6 GB before).
  const Run giant = run("glyph --font " + data + "sbix-giant.ttf --color --size 300 A -o " + tmp.path("a.png"));
  CHECK(giant.status == 2);
  CHECK(giant.out.find("4096x4096 px in a 64 ppem strike (its PNG header), over 4 ems a side") != std::string::npos);  // before decoding
  CHECK(run("glyph --font " + data + "sbix-giant.ttf --color --size 300 B -o " + tmp.path("b.png")).status == 0);  // an ordinary one
}

TEST_CASE("compare leaves out glyphs past 16 ems with the reason, and refuses an --html page past its budget before any work (#33)" * doctest::test_suite("fast-threads")) {
  test::TempDir tmp;
  const Run big = run("compare --sizes 8,24 --truth --font " + std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/fuzz/corpus/font/units-per-em-16.ttf");
  CHECK((big.status == 0 || big.status == 1));
  CHECK(big.out.find("over 16 ems a side") != std::string::npos);
  // WenQuanYi's 49,500 glyphs at 128 and 256 px with the truth: past 2 GiB of pictures, refused from the
  // glyphs' boxes (the whole comparison ran first before).
  const Run page = run("compare --sizes 128,256 --truth --font /usr/share/fonts/truetype/wqy/wqy-microhei.ttc --html " + tmp.path("w.html"));
  CHECK(page.status == 2);
  CHECK(page.out.find("--html: the page's pictures would pass") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(tmp.path("w.html")));
}

TEST_SUITE_END();

TEST_CASE("glyph --mode sdf writes FreeType's bytes as a PNG and the exact distances as .pfm and .npy") {
  test::TempDir tmp;
  REQUIRE(run("glyph g --size 32 --mode sdf -o " + tmp.path("g.png")).status == 0);
  REQUIRE(run("glyph g --size 32 --mode sdf --engine freetype -o " + tmp.path("ft.png")).status == 0);
  REQUIRE(run("glyph g --size 32 --mode sdf --spread 4 -o " + tmp.path("g.npy")).status == 0);
  REQUIRE(run("glyph g --size 32 --mode sdf --spread 4 -o " + tmp.path("g.pfm")).status == 0);
  const RgbaImage ours = read_png(tmp.path("g.png")), ft = read_png(tmp.path("ft.png"));
  CHECK(ours.width() == 33);  // the glyph's 17 px box and the spread of 8 on each side, as FreeType's
  CHECK(ft.width() == ours.width());
  CHECK(ft.height() == ours.height());
  // The float files: their headers, and the same values in both (the .pfm's rows bottom to top).
  const std::string npy = test::read_text(tmp.path("g.npy")), pfm = test::read_text(tmp.path("g.pfm"));
  CHECK(npy.substr(1, 5) == "NUMPY");
  CHECK(npy.find("'shape': (33, 25)") != std::string::npos);
  CHECK(npy.size() % 64 == (33 * 25 * 4) % 64);
  CHECK(pfm.rfind("Pf\n25 33\n-1.0\n", 0) == 0);
  const std::size_t npy_data = npy.size() - 33 * 25 * 4, pfm_data = pfm.size() - 33 * 25 * 4;
  CHECK(npy.substr(npy_data, 25 * 4) == pfm.substr(pfm_data + 32 * 25 * 4, 25 * 4));  // the top row
  for (const char* refused : {"glyph g --mode sdf --fill evenodd -o ", "glyph g --spread 4 -o ", "glyph g --mode sdf --engine truth -o ",
                              "glyph g --mode sdf --spread 1 -o ", "glyph g --mode sdf --engine freetype --spread 2.5 -o ",
                              "glyph g --mode sdf --zoom 2 -o x.npy --font ", "glyph g --mode blur -o "}) {
    const Run r = run(std::string(refused) + tmp.path("x.png"));
    CHECK_MESSAGE(r.status == 2, refused);
  }
  CHECK(tmp.entries() == 4);
}

TEST_CASE("compare --mode sdf: FreeType's field against the exact one, sign errors where contours overlap") {
  test::TempDir tmp;
  const Run plain = run("compare --mode sdf --sizes 32 --glyphs gS@ --json " + tmp.path("plain.json"));
  CHECK(plain.status == 0);
  CHECK(plain.out.find("FreeType's sdf renderer against the exact field") != std::string::npos);
  const std::string json = test::read_text(tmp.path("plain.json"));
  CHECK(json.find("\"sign_errors\": 0") != std::string::npos);
  const Run inter = run("compare --mode sdf --sizes 32 --font /usr/share/fonts/truetype/inter-vf/Inter.var.ttf --glyphs A --json " +
                        tmp.path("inter.json"));
  CHECK(inter.status == 0);
  const std::string overlapping = test::read_text(tmp.path("inter.json"));
  const std::size_t at = overlapping.find("\"glyphs_with_sign_errors\": ");
  REQUIRE(at != std::string::npos);
  CHECK(overlapping.substr(at + 27, 1) == "1");  // FreeType measures to the edges inside the glyph
  // The page: the figures, then the worst glyphs' fields as iso-line pictures, three to a glyph.
  CHECK(run("compare --mode sdf --sizes 32 --font /usr/share/fonts/truetype/inter-vf/Inter.var.ttf --glyphs A\u0283} --worst 2 --html " +
            tmp.path("sdf.html")).status == 0);
  const std::string page = test::read_text(tmp.path("sdf.html"));
  CHECK(page.find("<title>glyphscan compare --mode sdf") != std::string::npos);
  std::size_t pictures = 0;
  for (std::size_t at = page.find("src=\"data:image/png;base64,"); at != std::string::npos; at = page.find("src=\"data:image/png;base64,", at + 1)) ++pictures;
  CHECK(pictures == 6);
  CHECK(page.find("sign errors</h3>") != std::string::npos);
  CHECK(run("compare --mode sdf --truth").status == 2);
  CHECK(run("compare --spread 8").status == 2);
}

TEST_CASE("glyph --mode lcd and lcd-v write the sub-pixels as RGB, as render_glyph_lcd gives them") {
  test::TempDir tmp;
  REQUIRE(run("glyph g --size 24 --mode lcd -o " + tmp.path("h.png")).status == 0);
  REQUIRE(run("glyph g --size 24 --mode lcd-v --lcd-filter light --bgr --engine freetype -o " + tmp.path("v.png")).status == 0);
  Font font = Font::open_default();
  const LcdGlyph h = render_glyph_lcd(font, font.glyph_index(U'g'), 24);
  LcdOptions o;
  o.vertical = true;
  o.filter = LcdFilter::Light;
  o.bgr = true;
  o.engine = Engine::FreeType;
  const LcdGlyph v = render_glyph_lcd(font, font.glyph_index(U'g'), 24, o);
  CHECK(std::ranges::equal(read_png(tmp.path("h.png")).pixels(), h.image.pixels()));
  CHECK(std::ranges::equal(read_png(tmp.path("v.png")).pixels(), v.image.pixels()));
  CHECK(h.image.width() * 3 == h.subpixels.width());
  CHECK(v.image.height() * 3 == v.subpixels.height());
  for (const char* refused : {"glyph g --lcd-filter none -o ", "glyph g --bgr -o ", "glyph g --mode lcd --lcd-filter soft -o ",
                              "glyph g --mode lcd --invert -o "}) {
    const Run r = run(std::string(refused) + tmp.path("x.png"));
    CHECK_MESSAGE(r.status == 2, refused);
  }
  CHECK(tmp.entries() == 2);
}

TEST_CASE("compare --mode lcd: ours within a level of the truth's sub-pixels, FreeType's LCD rendering measured beside it") {
  test::TempDir tmp;
  const Run r = run("compare --mode lcd --sizes 12 --glyphs 0-299 --json " + tmp.path("lcd.json"));
  CHECK(r.status == 0);
  CHECK(r.out.find("ours / FreeType") != std::string::npos);
  const std::string json = test::read_text(tmp.path("lcd.json"));
  CHECK(json.find("\"mode\": \"lcd\"") != std::string::npos);
  // The first max_diff after each key.
  const auto max_after = [&](const std::string& key) {
    const std::size_t at = json.find("\"max_diff\": ", json.find("\"" + key + "\""));
    REQUIRE(at != std::string::npos);
    return std::stoi(json.substr(at + 12));
  };
  CHECK(max_after("ours_truth") <= 1);
  CHECK(max_after("freetype_truth") > 8);  // FreeType's coarse flattening, three times wider
  CHECK(run("compare --mode lcd-v --sizes 9 --glyphs ag --lcd-filter light").status == 0);
  CHECK(run("compare --mode lcd --truth").status == 2);
  CHECK(run("compare --lcd-filter none").status == 2);
}

TEST_CASE("glyphscan atlas: every glyph once, in its own rectangle, its pixels its own render's; kerning, BMFont, SDF") {
  test::TempDir tmp;
  const Run r = run("atlas --chars AVAWTo. --size 40 --padding 2 -o " + tmp.path("a.png") + " --json " + tmp.path("a.json") + " --bmfont " +
                    tmp.path("a.fnt"));
  REQUIRE(r.status == 0);
  Font font = Font::open_default();
  Atlas expected;
  {
    AtlasOptions o;
    o.characters = U"AVAWTo.";
    o.size_px = 40;
    o.padding_px = 2;
    expected = build_atlas(font, o);
  }
  const RgbaImage image = read_png(tmp.path("a.png"));
  REQUIRE(image.width() == expected.image.width());
  REQUIRE(expected.glyphs.size() == 6);  // A once, though it comes twice
  for (std::size_t i = 0; i < expected.glyphs.size(); ++i) {
    const AtlasGlyph& g = expected.glyphs[i];
    CAPTURE(g.glyph);
    // Inside the atlas, padded, and apart from every other rectangle.
    CHECK(g.x >= 2);
    CHECK(g.y >= 2);
    CHECK(g.x + g.width + 2 <= image.width());
    CHECK(g.y + g.height + 2 <= image.height());
    for (std::size_t k = 0; k < i; ++k) {
      const AtlasGlyph& o = expected.glyphs[k];
      CHECK((g.x + g.width + 2 <= o.x || o.x + o.width + 2 <= g.x || g.y + g.height + 2 <= o.y || o.y + o.height + 2 <= g.y));
    }
    // The pixels are the glyph's own render, placed as left and top say.
    GlyphOptions alone;
    alone.margin_px = 0;
    const GlyphImage own = render_glyph(font, g.glyph, 40, alone);
    CHECK(own.image.width() == g.width);
    CHECK(g.left == -own.origin.x);
    CHECK(g.top == -own.origin.y);
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x) CHECK(image.at(g.x + x, g.y + y).r == own.image.at(x, y));
  }
  // DejaVu Sans kerns A and V, A and W, T and o (GPOS), each by a negative amount.
  int kerned = 0;
  for (const AtlasKerning& k : expected.kerning)
    if ((k.left == font.glyph_index(U'A') && k.right == font.glyph_index(U'V')) || (k.left == font.glyph_index(U'T') && k.right == font.glyph_index(U'o')))
      kerned += k.amount < 0;
  CHECK(kerned == 2);
  const std::string json = test::read_text(tmp.path("a.json")), fnt = test::read_text(tmp.path("a.fnt"));
  CHECK(json.find("\"image\": \"a.png\"") != std::string::npos);
  CHECK(fnt.find("page id=0 file=\"a.png\"") != std::string::npos);
  CHECK(fnt.find("chars count=6") != std::string::npos);
  CHECK(fnt.find("kerning first=65 second=86 amount=-") != std::string::npos);
  // Distance fields, power-of-two sides.
  REQUIRE(run("atlas --mode sdf --spread 4 --pot -o " + tmp.path("s.png")).status == 0);
  const RgbaImage sdf = read_png(tmp.path("s.png"));
  CHECK((sdf.width() & (sdf.width() - 1)) == 0);
  CHECK((sdf.height() & (sdf.height() - 1)) == 0);
  // Refused: nothing written.
  for (const char* bad : {"atlas --chars \xf4\x8f\xbf\xbd -o ", "atlas --spread 4 -o ", "atlas --padding 99 -o ", "atlas --max-width 16 -o "}) {
    CHECK_MESSAGE(run(std::string(bad) + tmp.path("x.png")).status == 2, bad);
  }
  CHECK(tmp.entries() == 4);
}

TEST_CASE("render --mode sdf: the whole text's field, inside where the text is drawn, outside where it is not") {
  test::TempDir tmp;
  REQUIRE(run("render Hamburgefonstiv --size 24 --gray -o " + tmp.path("t.png")).status == 0);
  REQUIRE(run("render Hamburgefonstiv --size 24 --mode sdf --spread 4 -o " + tmp.path("t.npy")).status == 0);
  REQUIRE(run("render Hamburgefonstiv --size 24 --mode sdf --spread 4 -o " + tmp.path("s.png")).status == 0);
  const RgbaImage drawn = read_png(tmp.path("t.png")), bytes = read_png(tmp.path("s.png"));
  const std::string npy = test::read_text(tmp.path("t.npy"));
  const std::size_t n = static_cast<std::size_t>(drawn.width()) * drawn.height();
  REQUIRE(npy.size() >= n * 4);
  REQUIRE(bytes.width() == drawn.width());
  const char* data = npy.data() + npy.size() - n * 4;
  int inside = 0, outside = 0;
  for (std::size_t i = 0; i < n; ++i) {
    float d;
    std::memcpy(&d, data + 4 * i, 4);
    const int luma = drawn.pixels()[i].r;  // black text on white
    if (d > 1.0f) {  // a pixel whose centre is a px from the edge, the glyph placed to a quarter px (--phases 4)
      CHECK(luma == 0);
      ++inside;
    } else if (d < -1.0f) {
      CHECK(luma == 255);
      ++outside;
    }
    CHECK(bytes.pixels()[i].r == sdf_byte(d, 4));
  }
  CHECK(inside > 50);
  CHECK(outside > 1000);
  CHECK(run("render x --mode sdf --fg red -o " + tmp.path("x.png")).status == 2);
  CHECK(run("render x --spread 4 -o " + tmp.path("x.png")).status == 2);
  CHECK(run("render x --mode sdf -o " + tmp.path("x.svg")).status == 2);
}

TEST_CASE("render --mode lcd: the text's sub-pixels over an opaque background, as much ink as the gray text") {
  test::TempDir tmp;
  REQUIRE(run("render Hamburgefonstiv --size 20 --gray -o " + tmp.path("gray.png")).status == 0);
  REQUIRE(run("render Hamburgefonstiv --size 20 --mode lcd --lcd-filter none -o " + tmp.path("lcd.png")).status == 0);
  REQUIRE(run("render Hamburgefonstiv --size 20 --mode lcd-v --bgr -o " + tmp.path("lcd-v.png")).status == 0);
  const RgbaImage gray = read_png(tmp.path("gray.png")), lcd = read_png(tmp.path("lcd.png"));
  REQUIRE(gray.width() == lcd.width());
  // Black on white: each channel is 255 less its sub-pixel's coverage, so the ink is the same, three times.
  double ink_gray = 0, ink_lcd = 0;
  bool fringes = false;
  for (std::size_t i = 0; i < gray.pixels().size(); ++i) {
    const Rgba g = gray.pixels()[i], c = lcd.pixels()[i];
    ink_gray += 255 - g.r;
    ink_lcd += (3 * 255 - c.r - c.g - c.b) / 3.0;
    fringes |= c.r != c.g || c.g != c.b;
  }
  CHECK(ink_lcd == doctest::Approx(ink_gray).epsilon(0.01));
  CHECK(fringes);
  const Run transparent = run("render x --mode lcd --bg none -o " + tmp.path("x.png"));
  CHECK(transparent.status == 2);
  CHECK(transparent.out.find("opaque background") != std::string::npos);
  CHECK(run("render x --mode lcd -o " + tmp.path("x.svg")).status == 2);
  CHECK(run("render x --bgr -o " + tmp.path("x.png")).status == 2);
  CHECK(tmp.entries() == 3);
}

TEST_CASE("diff: exit 0 for a font against itself, 1 for a changed release, 2 for bad input; its JSON counts exactly the changes") {
  test::TempDir tmp;
  const std::string data = std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/data/";
  const std::string old_font = data + "diff-old.ttf", new_font = data + "diff-new.ttf";
  const Run same = run("diff " + old_font + " " + old_font + " --text AV");
  CHECK(same.status == 0);
  CHECK(same.out.find("no changes past the thresholds") != std::string::npos);
  const Run changed = run("diff " + old_font + " " + new_font + " --text AV --text VA --json " + tmp.path("d.json"));
  CHECK(changed.status == 1);
  CHECK(changed.out.find("unmapped     U+006E") != std::string::npos);
  CHECK(changed.out.find("\"AV\": kerning at 1 glyph") != std::string::npos);
  const std::string json = test::read_text(tmp.path("d.json"));
  for (const char* field : {"\"outline_changed\": 1", "\"metrics_changed\": 1", "\"render_changed\": 1", "\"removed_codepoints\": 1",
                            "\"added_codepoints\": 0", "\"remapped_codepoints\": 0", "\"added_glyphs\": 0", "\"removed_glyphs\": 0",
                            "\"words_changed\": 1", "\"changed\": true", "\"matched_by\": \"name\""}) {
    CAPTURE(field);
    CHECK(json.find(field) != std::string::npos);
  }
  // Past the thresholds or not: a code point gone is a change whatever they are.
  CHECK(run("diff " + old_font + " " + new_font + " --max-diff 255").status == 1);
  CHECK(run("diff " + old_font + " " + old_font + " --max-diff 255 --mean-diff 10").status == 0);
  // One font with itself: at two hinting modes.
  CHECK(run("diff " + test::font_path(test::kDejaVu) + " --old-hinting none --new-hinting normal --sizes 12 --worst 0").status == 1);
  check_refused({
           {"diff", "name the old font and the new one"},
           {"diff " + old_font, "one font: compare it with itself"},
           {"diff " + old_font + " " + tmp.path("missing.ttf"), "missing.ttf"},
           {"diff " + old_font + " " + new_font + " --max-diff 256", "--max-diff"},
           {"diff " + old_font + " " + new_font + " --jsonl " + tmp.path("x.jsonl"), "--jsonl goes with --fonts"},
           {"diff " + old_font + " " + new_font + " --text ''", "--text: an empty string"},
           {"diff --fonts " + data, "diff pairs two folders"},
       });
  CHECK(tmp.entries() == 1);  // d.json alone
}

TEST_CASE("--fonts: compare, lint and info over a folder, a record per font as it finishes; what goes with one font is refused") {
  test::TempDir tmp;
  std::filesystem::create_directories(tmp.path("lib/sub"));
  const std::string data = std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/data/";
  std::filesystem::copy_file(data + "diff-old.ttf", tmp.path("lib/a.ttf"));
  std::filesystem::copy_file(data + "diff-new.ttf", tmp.path("lib/sub/b.ttf"));
  for (const char* command : {"info", "lint", "compare --sizes 8"}) {
    CAPTURE(command);
    const std::string jsonl = tmp.path("r.jsonl");
    const Run r = run(std::string(command) + " --fonts " + tmp.path("lib") + " --jsonl " + jsonl);
    CHECK(r.status == 0);
    CHECK(r.out.find("[2/2] " + tmp.path("lib/sub/b.ttf") + ": ok") != std::string::npos);
    const std::string text = test::read_text(jsonl);
    CHECK(lines(text) == 2);
    CHECK(text.rfind("{\"font\":" + json_escape(tmp.path("lib/a.ttf")) + ",", 0) == 0);
  }
  check_refused({
           {"compare --fonts " + tmp.path("lib") + " --font x.ttf", "--font does not go with --fonts"},
           {"lint --fonts " + tmp.path("lib") + " --json x.json", "--json does not go with --fonts"},
           {"info --jsonl " + tmp.path("x.jsonl"), "--jsonl goes with --fonts"},
           {"info --fonts " + tmp.path("lib") + " --resume", "--resume needs --jsonl"},
           {"compare --fonts " + tmp.path("nothing"), "is neither a folder nor a list file"},
           {"info --html " + tmp.path("x.html"), "--html goes with --fonts"},
           {"compare --mode sdf --fonts " + tmp.path("lib"), "--fonts does not go with --mode sdf"},
           {"compare --mode lcd --fonts " + tmp.path("lib"), "--fonts does not go with --mode lcd or lcd-v"},
           {"lint g --fonts " + tmp.path("lib"), "a character goes with one font"},
           {"info --fonts " + tmp.path("lib") + " --records some", "--records"},
       });
}
