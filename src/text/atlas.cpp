#include "glyphscan/text/atlas.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "glyphscan/font/glyph.hpp"
#include "glyphscan/font/json.hpp"
#include "glyphscan/raster/distance.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/names.hpp"
#include "glyphscan/raster/utf8.hpp"
#include "glyphscan/text/layout.hpp"
#include "glyphscan/text/options.hpp"

namespace glyphscan {
namespace {

// Glyphs an atlas takes at most (its kerning is shaped pair by pair: the square of this).
constexpr std::size_t kMaxAtlasGlyphs = 4096;
// Pairs whose kerning is measured at most; past it the rest are left out (a CJK set's pairs are millions).
constexpr std::size_t kMaxKerningPairs = std::size_t{1} << 16;

struct Tile {
  GrayImage image;
  std::size_t index;  // into the atlas's glyphs
};

// Skyline bottom-left packing: each tile, tallest first, goes where its top edge is lowest along the
// skyline (the height of what is packed so far at each x), leftmost among equals.
int pack(std::vector<Tile>& tiles, std::vector<AtlasGlyph>& glyphs, int width, int padding) {
  std::vector<int> sky(static_cast<std::size_t>(width), padding);
  std::sort(tiles.begin(), tiles.end(), [](const Tile& a, const Tile& b) {
    return a.image.height() != b.image.height() ? a.image.height() > b.image.height() : a.index < b.index;
  });
  int height = padding;
  for (const Tile& t : tiles) {
    const int w = t.image.width() + padding, h = t.image.height() + padding;
    if (w + padding > width) throw Error("a glyph of " + std::to_string(t.image.width()) + " px is wider than the atlas may be");
    int best_x = -1, best_y = 0;
    for (int x = padding; x + w <= width; ++x) {
      const int y = *std::max_element(sky.begin() + x, sky.begin() + x + w);
      if (best_x < 0 || y < best_y) {
        best_x = x;
        best_y = y;
      }
    }
    for (int x = best_x; x < best_x + w; ++x) sky[static_cast<std::size_t>(x)] = best_y + h;
    AtlasGlyph& g = glyphs[t.index];
    g.x = best_x;
    g.y = best_y;
    height = std::max(height, best_y + h);
  }
  return height;
}

int next_power_of_two(int v) {
  int p = 1;
  while (p < v) p <<= 1;
  return p;
}

}  // namespace

Atlas build_atlas(Font& font, const AtlasOptions& o) {
  if (o.padding_px < 0 || o.padding_px > 64) throw Error("atlas padding " + std::to_string(o.padding_px) + " px is out of range (valid: 0 to 64)");
  if (o.max_width_px < 16 || o.max_width_px > 16384)
    throw Error("atlas width " + std::to_string(o.max_width_px) + " px is out of range (valid: 16 to 16384)");
  Atlas atlas;
  atlas.size_px = o.size_px;
  atlas.sdf = o.sdf;
  atlas.spread_px = o.sdf ? o.spread_px : 0;
  std::map<unsigned, std::size_t> slot;  // glyph -> its entry
  auto add = [&](unsigned glyph, std::optional<char32_t> cp) {
    auto [it, fresh] = slot.emplace(glyph, atlas.glyphs.size());
    if (fresh) {
      if (atlas.glyphs.size() >= kMaxAtlasGlyphs) throw Error("an atlas takes at most " + std::to_string(kMaxAtlasGlyphs) + " glyphs");
      atlas.glyphs.push_back(AtlasGlyph{glyph});
    }
    std::vector<char32_t>& codepoints = atlas.glyphs[it->second].codepoints;
    if (cp && std::find(codepoints.begin(), codepoints.end(), *cp) == codepoints.end()) codepoints.push_back(*cp);
  };
  for (char32_t c : o.characters)
    if (const unsigned g = font.glyph_index(c)) add(g, c);
  for (unsigned g : o.glyphs) {
    font.check_glyph_index(g);
    add(g, std::nullopt);
  }
  if (atlas.glyphs.empty()) throw Error("the atlas's set has no glyph that '" + font.name() + "' has");

  std::vector<Tile> tiles;
  std::int64_t area = 0;
  int widest = 0;
  GlyphOptions gray;
  gray.margin_px = 0;
  gray.hinting = o.hinting;
  for (std::size_t i = 0; i < atlas.glyphs.size(); ++i) {
    AtlasGlyph& g = atlas.glyphs[i];
    Tile t{GrayImage(), i};
    Vec2 origin;
    if (o.sdf) {
      GlyphField f = render_glyph_sdf(font, g.glyph, o.size_px, o.spread_px, Engine::Ours, o.hinting);
      t.image = std::move(f.bytes);
      origin = f.origin;
    } else {
      GlyphImage image = render_glyph(font, g.glyph, o.size_px, gray);
      t.image = std::move(image.image);
      origin = image.origin;
    }
    g.advance = font.loaded_metrics().advance_px;
    g.width = t.image.width();
    g.height = t.image.height();
    g.left = -origin.x;
    g.top = -origin.y;
    area += std::int64_t{g.width + o.padding_px} * (g.height + o.padding_px);
    widest = std::max(widest, g.width);
    tiles.push_back(std::move(t));
  }
  // As square as the glyphs allow, at least the widest glyph wide.
  int width = std::max(widest + 2 * o.padding_px, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(area)) * 1.05)) + o.padding_px);
  if (o.power_of_two) width = next_power_of_two(width);
  if (width > o.max_width_px) throw Error("the atlas would be " + std::to_string(width) + " px wide, past --max-width " + std::to_string(o.max_width_px));
  int height = pack(tiles, atlas.glyphs, width, o.padding_px);
  if (o.power_of_two) height = next_power_of_two(height);
  if (height > o.max_width_px) throw Error("the atlas would be " + std::to_string(height) + " px tall, past " + std::to_string(o.max_width_px));
  atlas.image = GrayImage(width, height, 0);
  for (const Tile& t : tiles) {
    const AtlasGlyph& g = atlas.glyphs[t.index];
    for (int y = 0; y < g.height; ++y) std::copy_n(t.image.row(y), g.width, atlas.image.row(g.y + y) + g.x);
  }

  const FaceMetrics m = font.metrics();
  const double scale = o.size_px / std::max(1, m.units_per_em);
  atlas.ascender = m.ascender * scale;
  atlas.descender = m.descender * scale;
  atlas.line_height = (m.ascender - m.descender + m.line_gap) * scale;

  // Kerning: the pair shaped together against the two alone, for the characters of the set.
  std::vector<std::pair<char32_t, unsigned>> chars;
  for (const AtlasGlyph& g : atlas.glyphs)
    if (!g.codepoints.empty()) chars.emplace_back(g.codepoints.front(), g.glyph);
  TextOptions shaping;
  shaping.size_px = o.size_px;
  shaping.hinting = o.hinting;
  std::map<char32_t, double> alone;
  for (const auto& [c, g] : chars) {
    const std::vector<GlyphPosition> p = shape_text(font, std::u32string(1, c), shaping);
    alone[c] = p.size() == 1 ? p[0].x_advance : NAN;
  }
  std::size_t pairs = 0;
  for (const auto& [a, ga] : chars)
    for (const auto& [b, gb] : chars) {
      if (++pairs > kMaxKerningPairs) break;
      const std::vector<GlyphPosition> p = shape_text(font, std::u32string{a, b}, shaping);
      if (p.size() != 2 || p[0].glyph != ga || p[1].glyph != gb) continue;  // a ligature or a substitution: no pair
      const double amount = p[0].x_advance - alone[a];
      if (std::isfinite(amount) && std::abs(amount) >= 1.0 / 128) atlas.kerning.push_back({ga, gb, amount});
    }
  return atlas;
}

std::string atlas_json(const Atlas& atlas, const Font& font, const std::string& image_file) {
  JsonWriter j;
  j.begin_object();
  j.field("font", font.name()).field("instance", font.instance_label()).field("image", image_file);
  j.field("width", atlas.image.width()).field("height", atlas.image.height()).field("size_px", atlas.size_px);
  j.field("mode", atlas.sdf ? "sdf" : "gray");
  if (atlas.sdf) j.field("spread_px", atlas.spread_px);
  j.field("ascender", atlas.ascender).field("descender", atlas.descender).field("line_height", atlas.line_height);
  j.key("glyphs").begin_array();
  for (const AtlasGlyph& g : atlas.glyphs) {
    j.begin_object().field("glyph", g.glyph).field("name", font.glyph_name(g.glyph));
    j.key("codepoints").begin_array();
    for (char32_t c : g.codepoints) j.value(static_cast<std::int64_t>(c));
    j.end_array();
    j.field("x", g.x).field("y", g.y).field("w", g.width).field("h", g.height);
    j.field("left", g.left).field("top", g.top).field("advance", g.advance).end_object();
  }
  j.end_array();
  j.key("kerning").begin_array();
  for (const AtlasKerning& k : atlas.kerning) j.begin_object().field("left", k.left).field("right", k.right).field("amount", k.amount).end_object();
  j.end_array();
  j.end_object();
  return j.str();
}

std::string atlas_bmfont(const Atlas& atlas, const Font& font, const std::string& image_file) {
  auto r = [](double v) { return std::to_string(static_cast<long>(std::lround(v))); };
  auto quoted = [](const std::string& s) {
    std::string out;
    for (char c : printable(s)) out += c == '"' ? '\'' : c;
    return "\"" + out + "\"";
  };
  std::string out = "info face=" + quoted(font.name()) + " size=" + r(atlas.size_px) + " bold=0 italic=0 charset=\"\" unicode=1 stretchH=100 smooth=1 aa=1 padding=0,0,0,0 spacing=0,0\n";
  out += "common lineHeight=" + r(atlas.line_height) + " base=" + r(atlas.ascender) + " scaleW=" + std::to_string(atlas.image.width()) +
         " scaleH=" + std::to_string(atlas.image.height()) + " pages=1 packed=0\n";
  out += "page id=0 file=" + quoted(image_file) + "\n";
  std::size_t count = 0;
  for (const AtlasGlyph& g : atlas.glyphs) count += g.codepoints.size();
  out += "chars count=" + std::to_string(count) + "\n";
  std::map<unsigned, std::vector<char32_t>> codepoints_of;
  for (const AtlasGlyph& g : atlas.glyphs) {
    codepoints_of[g.glyph] = g.codepoints;
    // BMFont's offsets are from the line's top: the baseline is `base` below it.
    for (char32_t c : g.codepoints)
      out += "char id=" + std::to_string(static_cast<std::uint32_t>(c)) + " x=" + std::to_string(g.x) + " y=" + std::to_string(g.y) +
             " width=" + std::to_string(g.width) + " height=" + std::to_string(g.height) + " xoffset=" + r(g.left) +
             " yoffset=" + r(atlas.ascender + g.top) + " xadvance=" + r(g.advance) + " page=0 chnl=15\n";
  }
  std::string kernings;
  std::size_t kerning_count = 0;
  for (const AtlasKerning& k : atlas.kerning) {
    if (std::lround(k.amount) == 0) continue;
    for (char32_t a : codepoints_of[k.left])
      for (char32_t b : codepoints_of[k.right]) {
        kernings += "kerning first=" + std::to_string(static_cast<std::uint32_t>(a)) + " second=" + std::to_string(static_cast<std::uint32_t>(b)) +
                    " amount=" + r(k.amount) + "\n";
        ++kerning_count;
      }
  }
  out += "kernings count=" + std::to_string(kerning_count) + "\n" + kernings;
  return out;
}

}  // namespace glyphscan
