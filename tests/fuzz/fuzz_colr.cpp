// Fuzz target (d): COLR and CPAL bytes -> glyphscan's own COLR v1 reader and the COLR v0 and CPAL paths, in a
// minimal font. The input is a 4-byte big-endian length n, then n bytes of COLR, then the CPAL table; both
// replace those of tests/data/colr-v1.ttf (16 glyphs of outlines, "a" to "p"), whose other tables are kept.
// Every glyph is painted at two sizes and two phases; errors are answers, a crash or a hang is a finding.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "glyphscan/font/file_io.hpp"
#include "glyphscan/font/paint.hpp"
#include "glyphscan/raster/error.hpp"

using namespace glyphscan;

namespace {

std::uint32_t be32(const std::uint8_t* p) { return std::uint32_t{p[0]} << 24 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[2]} << 8 | p[3]; }
void put32(std::vector<std::uint8_t>& v, std::size_t at, std::uint32_t x) {
  for (int k = 0; k < 4; ++k) v[at + k] = static_cast<std::uint8_t>(x >> (24 - 8 * k));
}

// The template's tables by tag, read once.
struct Table {
  std::string tag;
  std::vector<std::uint8_t> data;
};
const std::vector<Table>& template_tables() {
  static const std::vector<Table> tables = [] {
    const std::vector<std::uint8_t> font = read_file(GLYPHSCAN_SOURCE_DIR "/tests/data/colr-v1.ttf", "template font");
    std::vector<Table> out;
    const std::size_t count = std::size_t{font[4]} << 8 | font[5];
    for (std::size_t i = 0; i < count; ++i) {
      const std::uint8_t* rec = &font[12 + 16 * i];
      const std::uint32_t offset = be32(rec + 8), length = be32(rec + 12);
      out.push_back({std::string(reinterpret_cast<const char*>(rec), 4), {font.begin() + offset, font.begin() + offset + length}});
    }
    return out;
  }();
  return tables;
}

// An sfnt of the template's tables with COLR and CPAL replaced (checksums left zero: FreeType ignores them).
std::vector<std::uint8_t> font_with(const std::uint8_t* colr, std::size_t colr_size, const std::uint8_t* cpal, std::size_t cpal_size) {
  const std::vector<Table>& tables = template_tables();
  std::vector<std::uint8_t> out(12 + 16 * tables.size(), 0);
  put32(out, 0, 0x00010000);
  out[4] = static_cast<std::uint8_t>(tables.size() >> 8);
  out[5] = static_cast<std::uint8_t>(tables.size());
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const Table& t = tables[i];
    const bool is_colr = t.tag == "COLR", is_cpal = t.tag == "CPAL";
    const std::uint8_t* data = is_colr ? colr : is_cpal ? cpal : t.data.data();
    const std::size_t size = is_colr ? colr_size : is_cpal ? cpal_size : t.data.size();
    const std::size_t at = out.size();
    std::memcpy(&out[12 + 16 * i], t.tag.data(), 4);
    put32(out, 12 + 16 * i + 8, static_cast<std::uint32_t>(at));
    put32(out, 12 + 16 * i + 12, static_cast<std::uint32_t>(size));
    out.insert(out.end(), data, data + size);
    out.resize((out.size() + 3) & ~std::size_t{3}, 0);
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 4) return 0;
  const std::size_t colr_size = std::min<std::size_t>(be32(data), size - 4);
  auto bytes = std::make_shared<const std::vector<std::uint8_t>>(font_with(data + 4, colr_size, data + 4 + colr_size, size - 4 - colr_size));
  try {
    Font font = Font::from_memory(bytes, "fuzz-colr", 0, FontNeeds::OutlinesOrColor);
    for (double px : {11.0, 48.0}) {
      font.set_pixel_size(px);
      for (unsigned g = 0; g < static_cast<unsigned>(font.num_glyphs()); ++g)
        for (const Vec2 phase : {Vec2{0, 0}, Vec2{0.25, 0.5}}) {
          try {
            (void)paint_color_glyph(font, g, phase, PaintOptions{});
            PaintOptions other;
            other.palette = 1;  // a palette the font may lack: refused, not read past the table
            (void)paint_color_glyph(font, g, phase, other);
          } catch (const Error&) {
          }
        }
    }
  } catch (const Error&) {
  }
  return 0;
}
