// The report pages' format, read back here as the page's script reads it (src/tools/report/report.js): each
// chunk of pictures decodes to exactly the images compare_font compared, the page is ASCII but for the
// chunks, and no text from a font can end a script element. tests/browser checks the pages in chromium.
#include <doctest/doctest.h>
#include <zlib.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "glyphscan/font/freetype.hpp"
#include "glyphscan/tools/compare.hpp"
#include "glyphscan/tools/report_html.hpp"
#include "test_support.hpp"

using namespace glyphscan;

TEST_SUITE_BEGIN("fast-report");

namespace {

// The page's chunk scripts, as bytes: '=' escapes the next byte, moved up by 64.
std::vector<std::vector<std::uint8_t>> chunk_scripts(const std::string& page) {
  std::vector<std::vector<std::uint8_t>> chunks;
  const std::string open = "<script type=\"application/octet-stream\" id=\"chunk-";
  for (std::size_t at = 0; (at = page.find(open, at)) != std::string::npos;) {
    CHECK(page.compare(at + open.size(), std::to_string(chunks.size()).size(), std::to_string(chunks.size())) == 0);
    const std::size_t begin = page.find('>', at) + 1, end = page.find("</script>", begin);
    std::vector<std::uint8_t> bytes;
    for (std::size_t i = begin; i < end; ++i) {
      const auto c = static_cast<std::uint8_t>(page[i]);
      REQUIRE(c != 0);
      REQUIRE(c != '\r');
      REQUIRE(c != '<');
      bytes.push_back(c == '=' ? static_cast<std::uint8_t>(page[++i] - 64) : c);
    }
    chunks.push_back(bytes);
    at = end;
  }
  return chunks;
}

std::vector<std::uint8_t> inflate(const std::vector<std::uint8_t>& in) {
  std::vector<std::uint8_t> out(64 << 20);
  uLongf size = out.size();
  REQUIRE(uncompress(out.data(), &size, in.data(), in.size()) == Z_OK);
  out.resize(size);
  return out;
}

struct Reader {
  const std::vector<std::uint8_t>& b;
  std::size_t at = 0;
  std::uint64_t varint() {
    std::uint64_t v = 0;
    for (int shift = 0;; shift += 7) {
      const std::uint8_t c = b.at(at++);
      v |= std::uint64_t{c & 127u} << shift;
      if (c < 128) return v;
    }
  }
  std::int64_t zigzag() {
    const std::uint64_t z = varint();
    return static_cast<std::int64_t>(z >> 1) ^ -static_cast<std::int64_t>(z & 1);
  }
};

// The page outside its chunk scripts.
std::string without_chunks(const std::string& page) {
  std::string out;
  std::size_t at = 0;
  for (std::size_t open; (open = page.find("<script type=\"application/octet-stream\"", at)) != std::string::npos;) {
    out.append(page, at, open - at);
    at = page.find("</script>", open);
  }
  return out + page.substr(at);
}

}  // namespace

TEST_CASE("compare --html: every chunk decodes to the images compare_font compared, at each glyph's worst phase" * doctest::test_suite("fast-threads")) {
  Font font = Font::open_default();
  CompareOptions o;
  o.sizes = {8, 24, 13.5};
  o.phases = 2;
  o.truth = true;
  for (char c : std::string("Ag%.")) o.glyphs.push_back(font.glyph_index(static_cast<unsigned char>(c)));
  for (unsigned g = 100; g < 120; ++g) o.glyphs.push_back(g);  // 24 glyphs: two chunks, the second part full
  CompareHtmlData data(o, o.glyphs.size());
  o.on_glyph = data.keeper();
  const CompareReport report = compare_font(font, o);
  const std::string page = compare_html(font, o, report, data, ReportRun{"glyphscan compare --html x.html", 8, {}});

  CHECK(page.rfind("<!doctype html>", 0) == 0);
  CHECK(page.find("<meta charset=\"windows-1252\">") != std::string::npos);
  CHECK(page.find("/*@") == std::string::npos);
  const std::string rest = without_chunks(page);
  CHECK(std::all_of(rest.begin(), rest.end(), [](char c) { return static_cast<unsigned char>(c) < 0x80; }));
  CHECK(rest.find("DejaVu Sans (built in) &#8212; glyphscan compare</title>") != std::string::npos);

  const auto chunks = chunk_scripts(page);
  REQUIRE(chunks.size() == 2);
  const std::size_t sizes = o.sizes.size(), glyphs = o.glyphs.size();
  GlyphRender r;
  for (std::size_t c = 0; c < chunks.size(); ++c) {
    const std::vector<std::uint8_t> bytes = inflate(chunks[c]);
    Reader in{bytes};
    struct Head {
      std::size_t item;
      int width, height;
      std::int64_t x64, y64;
      bool outline;
    };
    std::vector<Head> heads;
    for (std::size_t g = c * 16; g < std::min(glyphs, c * 16 + 16); ++g)
      for (std::size_t s = 0; s < sizes; ++s) {
        REQUIRE(in.varint() == 1);  // every glyph here loads
        Head h{s * glyphs + g, 0, 0, 0, 0, false};
        h.width = static_cast<int>(in.varint());
        h.height = static_cast<int>(in.varint());
        h.x64 = in.zigzag();
        h.y64 = in.zigzag();
        h.outline = in.varint() == 1;
        CHECK(h.outline == (s == 1));  // unhinted: the largest size's outline stands for all
        heads.push_back(h);
      }
    // Each item is the render of its worst phase, plane by plane.
    std::vector<GrayImage> want[3];
    for (const Head& h : heads) {
      const GlyphComparison& g = report.glyphs[h.item];
      font.set_pixel_size(g.px);
      FT_Outline& ft = font.load_outline(g.glyph);
      const Placement place = compare_placement(ft, g.worst_phase, o.phases);
      CHECK(place.width == h.width);
      CHECK(place.height == h.height);
      CHECK(place.origin.x64 == h.x64);
      CHECK(place.origin.y64 == h.y64);
      render_glyph_both(font, ft, place, o, r);
      want[0].push_back(r.ours);
      want[1].push_back(r.freetype);
      want[2].push_back(r.truth);
    }
    for (int plane = 0; plane < 3; ++plane)
      for (std::size_t k = 0; k < heads.size(); ++k) {
        const auto ours = want[0][k].pixels(), expect = want[plane][k].pixels();
        bool same = true;
        for (std::size_t p = 0; p < ours.size(); ++p) {
          const std::uint8_t stored = bytes.at(in.at++);
          same &= static_cast<std::uint8_t>(plane == 0 ? stored : ours[p] + stored) == expect[p];
        }
        CHECK_MESSAGE(same, "plane " << plane << " of item " << heads[k].item);
      }
    // Then the kept outlines: the glyph's points, relative to the pen, y down.
    for (const Head& h : heads) {
      if (!h.outline) continue;
      const GlyphComparison& g = report.glyphs[h.item];
      font.set_pixel_size(g.px);
      const FT_Outline& ft = font.load_outline(g.glyph);
      REQUIRE(in.varint() == static_cast<std::uint64_t>(ft.n_contours));
      std::int64_t x = 0, y = 0;
      int point = 0;
      for (int k = 0; k < ft.n_contours; ++k) {
        REQUIRE(in.varint() == static_cast<std::uint64_t>(ft.contours[k] - point + 1));
        for (; point <= ft.contours[k]; ++point) {
          const int tag = bytes.at(in.at++);
          x += in.zigzag();
          y += in.zigzag();
          CHECK(tag == (FT_CURVE_TAG(ft.tags[point]) == FT_CURVE_TAG_ON ? 0 : FT_CURVE_TAG(ft.tags[point]) == FT_CURVE_TAG_CONIC ? 1 : 2));
          CHECK(x == ft.points[point].x);
          CHECK(y == -ft.points[point].y);
        }
      }
    }
    CHECK(in.at == bytes.size());
  }
}

TEST_CASE("report pages: a font's names cannot end a script element or leave ASCII") {
  std::ifstream file(test::font_path(test::kDejaVu), std::ios::binary);
  auto bytes = std::make_shared<const std::vector<std::uint8_t>>(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
  Font font = Font::from_memory(bytes, "</script><!--<script>é\"&", 0);
  const std::vector<unsigned> glyphs = {font.glyph_index('A'), font.glyph_index('g')};
  LintOptions options;
  const std::vector<LintResult> results = {lint_glyph(font, glyphs[0], options), lint_glyph(font, glyphs[1], options)};
  const std::string page = lint_html(font, glyphs, options, results, ReportRun{"glyphscan lint 'é'", {}, {}});
  CHECK(std::all_of(page.begin(), page.end(), [](char c) { return static_cast<unsigned char>(c) < 0x80; }));
  // The name is in the title as character references, and in the data with '<' and é as \u escapes.
  CHECK(page.find("<title>&lt;/script&gt;&lt;!--&lt;script&gt;&#233;&quot;&amp; &#8212; glyphscan lint</title>") != std::string::npos);
  CHECK(page.find("\"font\":\"\\u003c/script>\\u003c!--\\u003cscript>\\u00e9\\\"&\"") != std::string::npos);
  CHECK(page.find("\"command\":\"glyphscan lint '\\u00e9'\"") != std::string::npos);
  const std::size_t data = page.find("<script id=\"report-data\" type=\"application/json\">");
  REQUIRE(data != std::string::npos);
  const std::size_t end = page.find("</script>", data);
  CHECK(page.find('<', data + 1) == end);  // nothing in the data opens a tag
}

TEST_SUITE_END();
