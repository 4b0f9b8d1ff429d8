// Every outline format FreeType reads goes through our pipeline: TrueType, CFF, Type 1, WOFF,
// collections and variable fonts at their default instance. The collection and the WOFF file are built
// here from the bundled fonts; Type 1 and the variable font come from Debian packages that
// .ci/install-deps installs (fonts-urw-base35, fonts-inter-variable).
#include <doctest/doctest.h>
#include <brotli/encode.h>
#include <zlib.h>

#include <ft2build.h>
#include FT_FONT_FORMATS_H

#include <cstring>

#include "glyphscan/font/file_io.hpp"
#include "glyphscan/font/font.hpp"
#include "glyphscan/font/freetype.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/flatten.hpp"
#include "glyphscan/raster/raster.hpp"
#include "glyphscan/tools/compare.hpp"
#include "test_support.hpp"

using namespace glyphscan;

TEST_SUITE_BEGIN("fast-font");
using Bytes = std::vector<std::uint8_t>;

namespace {

const char* const kType1 = "/usr/share/fonts/X11/Type1/NimbusSans-Regular.pfb";
const char* const kVariable = "/usr/share/fonts/truetype/inter-vf/Inter-roman.var.ttf";

std::uint32_t be32(const Bytes& b, std::size_t at) {
  return std::uint32_t{b[at]} << 24 | std::uint32_t{b[at + 1]} << 16 | std::uint32_t{b[at + 2]} << 8 | b[at + 3];
}
std::uint16_t be16(const Bytes& b, std::size_t at) { return static_cast<std::uint16_t>(b[at] << 8 | b[at + 1]); }
void put32(Bytes& b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
}
void append32(Bytes& b, std::uint32_t v) {
  b.resize(b.size() + 4);
  put32(b, b.size() - 4, v);
}
void pad4(Bytes& b) { b.resize((b.size() + 3) & ~std::size_t{3}); }

struct Table {
  std::uint32_t tag, checksum;
  Bytes data;
};

std::vector<Table> tables_of(const Bytes& sfnt) {
  std::vector<Table> t;
  const int n = be16(sfnt, 4);
  for (int i = 0; i < n; ++i) {
    const std::size_t rec = 12 + 16 * static_cast<std::size_t>(i);
    const std::uint32_t off = be32(sfnt, rec + 8), len = be32(sfnt, rec + 12);
    t.push_back({be32(sfnt, rec), be32(sfnt, rec + 4), Bytes(sfnt.begin() + off, sfnt.begin() + off + len)});
  }
  return t;
}

// A TrueType collection of the given fonts: 'ttcf' header, then each font's directory and tables, with
// offsets rewritten to be from the start of the collection.
Bytes make_collection(const std::vector<Bytes>& fonts) {
  Bytes out = {'t', 't', 'c', 'f', 0, 1, 0, 0};
  append32(out, static_cast<std::uint32_t>(fonts.size()));
  const std::size_t offsets_at = out.size();
  out.resize(out.size() + 4 * fonts.size());
  for (std::size_t f = 0; f < fonts.size(); ++f) {
    pad4(out);
    put32(out, offsets_at + 4 * f, static_cast<std::uint32_t>(out.size()));
    const std::vector<Table> tables = tables_of(fonts[f]);
    const std::size_t dir = out.size();
    out.insert(out.end(), fonts[f].begin(), fonts[f].begin() + 12 + 16 * static_cast<long>(tables.size()));
    for (std::size_t i = 0; i < tables.size(); ++i) {
      pad4(out);
      put32(out, dir + 12 + 16 * i + 8, static_cast<std::uint32_t>(out.size()));
      out.insert(out.end(), tables[i].data.begin(), tables[i].data.end());
    }
  }
  return out;
}

// WOFF 1.0: a 44-byte header, 20-byte table entries, each table zlib-compressed when that is smaller.
Bytes make_woff(const Bytes& sfnt) {
  const std::vector<Table> tables = tables_of(sfnt);
  Bytes out(44 + 20 * tables.size());
  std::uint32_t total_sfnt = 12 + 16 * static_cast<std::uint32_t>(tables.size());
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const Table& t = tables[i];
    uLongf clen = compressBound(static_cast<uLong>(t.data.size()));
    Bytes z(clen);
    compress2(z.data(), &clen, t.data.data(), static_cast<uLong>(t.data.size()), 9);
    const bool use_z = clen < t.data.size();
    pad4(out);
    const std::size_t e = 44 + 20 * i;
    put32(out, e, t.tag);
    put32(out, e + 4, static_cast<std::uint32_t>(out.size()));
    put32(out, e + 8, static_cast<std::uint32_t>(use_z ? clen : t.data.size()));
    put32(out, e + 12, static_cast<std::uint32_t>(t.data.size()));
    put32(out, e + 16, t.checksum);
    if (use_z)
      out.insert(out.end(), z.begin(), z.begin() + static_cast<long>(clen));
    else
      out.insert(out.end(), t.data.begin(), t.data.end());
    total_sfnt += (static_cast<std::uint32_t>(t.data.size()) + 3) & ~3u;
  }
  pad4(out);
  put32(out, 0, 0x774F4646);  // 'wOFF'
  put32(out, 4, be32(sfnt, 0));
  put32(out, 8, static_cast<std::uint32_t>(out.size()));
  out[12] = static_cast<std::uint8_t>(tables.size() >> 8);
  out[13] = static_cast<std::uint8_t>(tables.size());
  put32(out, 16, total_sfnt);
  return out;
}

// WOFF 2.0 of a CFF font (no glyf/loca, so every table takes the null transform): a 48-byte header, one
// directory entry per table (flags 63 = explicit tag, transform version 0; the length as UIntBase128),
// then every table concatenated and Brotli-compressed as one stream.
Bytes make_woff2(const Bytes& sfnt) {
  const std::vector<Table> tables = tables_of(sfnt);
  Bytes dir, stream;
  std::uint32_t total_sfnt = 12 + 16 * static_cast<std::uint32_t>(tables.size());
  for (const Table& t : tables) {
    dir.push_back(63);
    for (int k = 3; k >= 0; --k) dir.push_back(static_cast<std::uint8_t>(t.tag >> (8 * k)));
    std::uint32_t len = static_cast<std::uint32_t>(t.data.size());
    Bytes base128;
    do {
      base128.insert(base128.begin(), static_cast<std::uint8_t>((len & 0x7F) | (base128.empty() ? 0 : 0x80)));
      len >>= 7;
    } while (len);
    dir.insert(dir.end(), base128.begin(), base128.end());
    stream.insert(stream.end(), t.data.begin(), t.data.end());
    total_sfnt += (static_cast<std::uint32_t>(t.data.size()) + 3) & ~3u;
  }
  std::size_t clen = BrotliEncoderMaxCompressedSize(stream.size());
  Bytes compressed(clen);
  REQUIRE(BrotliEncoderCompress(BROTLI_DEFAULT_QUALITY, BROTLI_DEFAULT_WINDOW, BROTLI_MODE_FONT, stream.size(), stream.data(), &clen,
                                compressed.data()));
  compressed.resize(clen);
  Bytes out(48);
  out.insert(out.end(), dir.begin(), dir.end());
  out.insert(out.end(), compressed.begin(), compressed.end());
  pad4(out);
  put32(out, 0, 0x774F4632);  // 'wOF2'
  put32(out, 4, be32(sfnt, 0));
  put32(out, 8, static_cast<std::uint32_t>(out.size()));
  out[12] = static_cast<std::uint8_t>(tables.size() >> 8);
  out[13] = static_cast<std::uint8_t>(tables.size());
  put32(out, 16, total_sfnt);
  put32(out, 20, static_cast<std::uint32_t>(clen));
  out[24] = 1;  // major version 1.0
  return out;
}

// Renders character c through both engines; returns the stats and whether our outline had `kind`.
struct Rendered {
  DiffStats stats;
  bool has_quad = false, has_cubic = false;
};

Rendered render_both(Font& font, char32_t c, double px) {
  font.set_pixel_size(px);
  const unsigned g = font.glyph_index(c);
  REQUIRE(g != 0);
  FT_Outline& ft = font.load_outline(g);
  const Placement place = fit_canvas(ft, 2);
  Outline o;
  convert_outline(ft, place, o);
  GrayImage ours(place.width, place.height), theirs(place.width, place.height);
  Renderer().render(o, kDefaultTolerancePx, ours);
  freetype_render(font.library(), ft, place.origin, std::nullopt, theirs);
  Rendered r{diff_stats(ours, theirs)};
  for (const Segment& s : o.segments()) {
    r.has_quad |= s.kind == SegmentKind::Quad;
    r.has_cubic |= s.kind == SegmentKind::Cubic;
  }
  return r;
}

}  // namespace

TEST_CASE("TrueType gives quadratic segments, CFF cubic ones") {
  Font tt = Font::open(test::font_path(test::kDejaVu));
  const Rendered a = render_both(tt, U'o', 32);
  CHECK(a.has_quad);
  CHECK_FALSE(a.has_cubic);
  Font cff = Font::open(test::font_path(test::kCantarell));
  const Rendered b = render_both(cff, U'o', 32);
  CHECK(b.has_cubic);
  CHECK_FALSE(b.has_quad);
  CHECK(b.stats.ink_a > 50);
}

TEST_CASE("Type 1 fonts render with cubic segments") {
  Font t1 = Font::open(kType1);
  const Rendered r = render_both(t1, U'S', 48);
  CHECK(r.has_cubic);
  CHECK(r.stats.ink_a > 100);
  CHECK(r.stats.max_diff <= 56);
  CHECK(r.stats.mean_diff < 5);
}

TEST_CASE("variable fonts render at their default instance") {
  Font vf = Font::open(kVariable);
  CHECK(FT_HAS_MULTIPLE_MASTERS(vf.face()));
  const Rendered r = render_both(vf, U'a', 40);
  CHECK(r.stats.ink_a > 50);
  CHECK(r.stats.max_diff <= 30);
}

TEST_CASE("collections: every face opens by index and a bad index names the range") {
  const Bytes dejavu = read_file(test::font_path(test::kDejaVu), "font");
  const Bytes cantarell = read_file(test::font_path(test::kCantarell), "font");
  auto ttc = std::make_shared<const Bytes>(make_collection({dejavu, cantarell}));
  Font first = Font::from_memory(ttc, "pair.ttc", 0);
  CHECK(first.face_count() == 2);
  CHECK(first.num_glyphs() == Font::open(test::font_path(test::kDejaVu)).num_glyphs());
  Font second = Font::from_memory(ttc, "pair.ttc", 1);
  CHECK(std::string(second.face()->family_name) == "Cantarell");
  CHECK(render_both(second, U'g', 24).has_cubic);
  CHECK_THROWS_WITH_AS(Font::from_memory(ttc, "pair.ttc", 2), doctest::Contains("(valid: 0..1)"), Error);
}

TEST_CASE("WOFF2 fonts give exactly the outlines of the font they wrap") {
  const Bytes otf = read_file(test::font_path(test::kCantarell), "font");
  Font woff2 = Font::from_memory(std::make_shared<const Bytes>(make_woff2(otf)), "Cantarell.woff2");
  Font plain = Font::open(test::font_path(test::kCantarell));
  CHECK(woff2.num_glyphs() == plain.num_glyphs());
  for (char32_t c : {U'a', U'g', U'&'}) {
    const Rendered w = render_both(woff2, c, 20), p = render_both(plain, c, 20);
    CHECK(w.has_cubic);
    CHECK(w.stats.ink_a == doctest::Approx(p.stats.ink_a));
  }
}

TEST_CASE("WOFF fonts give exactly the outlines of the font they wrap") {
  const Bytes ttf = read_file(test::font_path(test::kDejaVu), "font");
  Font woff = Font::from_memory(std::make_shared<const Bytes>(make_woff(ttf)), "DejaVuSans.woff");
  Font plain = Font::open(test::font_path(test::kDejaVu));
  CHECK(std::string(FT_Get_Font_Format(woff.face())) == "TrueType");
  for (char32_t c : {U'a', U'g', U'&'}) {
    CHECK(render_both(woff, c, 20).stats.ink_a == doctest::Approx(render_both(plain, c, 20).stats.ink_a));
  }
}

TEST_SUITE_END();
