// diff_fonts: glyph pairing, outline and metric changes, renders on one grid, shaped words.
#include "glyphscan/text/font_diff.hpp"

#include "glyphscan/font/freetype.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/raster.hpp"
#include "glyphscan/raster/utf8.hpp"
#include "glyphscan/text/font_info.hpp"
#include "glyphscan/text/layout.hpp"
#include "glyphscan/text/whole_text.hpp"

namespace glyphscan {

int GlyphDiff::max_levels() const {
  int m = 0;
  for (const DiffStats& s : renders) m = std::max(m, s.max_diff);
  return m;
}

bool FontDiffReport::changed_past_thresholds() const {
  if (!added.empty() || !removed.empty() || !added_codepoints.empty() || !removed_codepoints.empty() || !remapped.empty() ||
      failed_glyphs > 0)
    return true;
  for (const GlyphDiff& g : changed)
    if (g.metrics_changed || g.render_changed) return true;
  for (const WordDiff& w : words)
    if (w.render_changed) return true;
  return false;
}

int FontDiffReport::worst_levels() const {
  int m = 0;
  for (const GlyphDiff& g : changed) m = std::max(m, g.max_levels());
  for (const WordDiff& w : words) m = std::max(m, w.render.max_diff);
  return m;
}

namespace {

bool past_thresholds(const DiffStats& s, const FontDiffOptions& o) {
  return s.max_diff > o.max_diff || (o.mean_diff && s.mean_diff > *o.mean_diff);
}

// Each glyph of a font with the key it is paired by (its name, or "#index" when it has none or shares it
// with an earlier glyph) and the code points that map to it.
struct GlyphTable {
  std::vector<DiffGlyphRef> glyphs;
  std::unordered_map<std::string, unsigned> by_key;
  std::map<char32_t, unsigned> cmap;
  bool named = false;

  explicit GlyphTable(const Font& font) : glyphs(static_cast<std::size_t>(font.num_glyphs())) {
    named = FT_HAS_GLYPH_NAMES(font.face());
    for (unsigned g = 0; g < glyphs.size(); ++g) {
      glyphs[g].glyph = g;
      std::string name = named ? font.glyph_name(g) : "";
      if (name.empty() || by_key.count(name)) name = "#" + std::to_string(g);
      by_key.emplace(name, g);
      glyphs[g].name = std::move(name);
    }
    for (const MappedCharacter& c : mapped_characters(font)) {
      cmap.emplace(c.code, c.glyph);
      if (c.glyph < glyphs.size()) glyphs[c.glyph].codepoints.push_back(c.code);
    }
  }
};

// Glyph pairs (old, new): by name when both fonts have names, else by code point, then the glyphs that no
// code point maps in either font by index.
std::vector<std::pair<unsigned, unsigned>> pair_glyphs(const GlyphTable& a, const GlyphTable& b, bool by_name) {
  std::vector<std::pair<unsigned, unsigned>> pairs;
  if (by_name) {
    for (const DiffGlyphRef& g : a.glyphs)
      if (const auto it = b.by_key.find(g.name); it != b.by_key.end()) pairs.emplace_back(g.glyph, it->second);
    return pairs;
  }
  std::vector<bool> a_used(a.glyphs.size()), b_used(b.glyphs.size());
  for (const auto& [u, ga] : a.cmap) {
    const auto it = b.cmap.find(u);
    if (it == b.cmap.end() || ga >= a_used.size() || it->second >= b_used.size() || a_used[ga] || b_used[it->second]) continue;
    a_used[ga] = b_used[it->second] = true;
    pairs.emplace_back(ga, it->second);
  }
  for (unsigned g = 0; g < std::min(a.glyphs.size(), b.glyphs.size()); ++g)
    if (!a_used[g] && !b_used[g] && a.glyphs[g].codepoints.empty() && b.glyphs[g].codepoints.empty()) {
      a_used[g] = b_used[g] = true;
      pairs.emplace_back(g, g);
    }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

// The outline in font units, kept (the font's slot is reused by the next load).
struct UnscaledOutline {
  OutlineShape shape;
  std::vector<FT_Vector> points;
  std::vector<char> tags;  // on the curve, conic or cubic control
  std::vector<short> ends;
};

UnscaledOutline unscaled_outline(Font& font, unsigned glyph, const GlyphTable& table) {
  UnscaledOutline o;
  for (const unsigned c : font.components(glyph))
    o.shape.components.push_back(c < table.glyphs.size() ? table.glyphs[c].name : "#" + std::to_string(c));
  const FT_Outline& ft = font.load_unscaled(glyph);
  const auto [advance, lsb] = font.unscaled_advance_lsb();
  o.shape.advance = advance;
  o.shape.lsb = lsb;
  o.shape.points = ft.n_points;
  o.shape.contours = ft.n_contours;
  o.points.assign(ft.points, ft.points + ft.n_points);
  for (int i = 0; i < ft.n_points; ++i) o.tags.push_back(static_cast<char>(FT_CURVE_TAG(ft.tags[i])));
  o.ends.assign(ft.contours, ft.contours + ft.n_contours);
  if (ft.n_points > 0) {
    std::int64_t* b = o.shape.box;
    b[0] = b[2] = ft.points[0].x;
    b[1] = b[3] = ft.points[0].y;
    for (const FT_Vector& p : o.points) {
      b[0] = std::min<std::int64_t>(b[0], p.x), b[1] = std::min<std::int64_t>(b[1], p.y);
      b[2] = std::max<std::int64_t>(b[2], p.x), b[3] = std::max<std::int64_t>(b[3], p.y);
    }
  }
  return o;
}

std::optional<UnscaledOutline> try_unscaled_outline(Font& font, unsigned glyph, const GlyphTable& table) {
  try {
    return unscaled_outline(font, glyph, table);
  } catch (const Error&) {
    return std::nullopt;
  }
}

// Whether the glyph loads at the size and fits a canvas (as PairRenderer needs it).
bool renderable(Font& font, unsigned glyph, double px, Hinting hinting) {
  try {
    font.set_pixel_size(px);
    fit_canvas(font.load_outline(glyph, hinting), 1);
    return true;
  } catch (const Error&) {
    return false;
  }
}

// Outline and metric changes between two glyphs' unscaled outlines.
void compare_outlines(const UnscaledOutline& a, const UnscaledOutline& b, GlyphDiff& d) {
  d.old_shape = a.shape;
  d.new_shape = b.shape;
  const bool same_structure = a.tags == b.tags && a.ends == b.ends && a.shape.components == b.shape.components;
  if (same_structure) {
    for (std::size_t i = 0; i < a.points.size(); ++i) {
      const double dx = static_cast<double>(a.points[i].x - b.points[i].x), dy = static_cast<double>(a.points[i].y - b.points[i].y);
      if (dx == 0 && dy == 0) continue;
      ++d.moved_points;
      d.max_move = std::max(d.max_move, std::hypot(dx, dy));
    }
  }
  d.outline_changed = !same_structure || d.moved_points > 0;
  d.metrics_changed = a.shape.advance != b.shape.advance || a.shape.lsb != b.shape.lsb;
}

// Both glyphs at one size on one canvas: the union of their pixel boxes, the pen at one whole pixel.
struct PairRenderer {
  Renderer renderer;
  DiffPictures pictures;

  void render(Font& old_font, Font& new_font, unsigned old_glyph, unsigned new_glyph, double px, const FontDiffOptions& o) {
    old_font.set_pixel_size(px);
    new_font.set_pixel_size(px);
    const FT_Outline& a = old_font.load_outline(old_glyph, o.old_hinting);
    const FT_Outline& b = new_font.load_outline(new_glyph, o.new_hinting);
    Rect box = outline_box_px(a);
    const Rect nb = outline_box_px(b);
    if (!nb.empty()) box.include(nb);
    const Placement place = fit_canvas(box, 1);
    pictures.old_image.resize(place.width, place.height);
    pictures.new_image.resize(place.width, place.height);
    render_outline(renderer, a, place, o.flattening, pictures.old_image);
    render_outline(renderer, b, place, o.flattening, pictures.new_image);
  }
};

TextOptions word_options(const FontDiffOptions& o, Hinting hinting) {
  TextOptions t;
  t.size_px = o.word_size_px;
  t.hinting = hinting;
  t.flattening = o.flattening;
  for (double& m : t.margin) m = 4;
  return t;
}

// The word laid out in one font, its outline on its canvas.
struct WordRender {
  TextLayout layout;
  Outline outline;
};
WordRender lay_out_word(Font& font, const std::u32string& text, const TextOptions& t) {
  std::vector<Font> fonts;
  fonts.push_back(font.clone());
  WordRender w;
  w.layout = layout_text(fonts, text, t);
  w.outline = text_outline_union(fonts, w.layout, t);
  return w;
}

DiffPictures render_word_pair(Font& old_font, Font& new_font, const std::u32string& text, const FontDiffOptions& o) {
  const WordRender a = lay_out_word(old_font, text, word_options(o, o.old_hinting));
  const WordRender b = lay_out_word(new_font, text, word_options(o, o.new_hinting));
  const int w = std::max(a.layout.width, b.layout.width), h = std::max(a.layout.height, b.layout.height);
  check_canvas_size(w, h);
  DiffPictures p{GrayImage(w, h), GrayImage(w, h)};
  Renderer renderer;
  renderer.render(a.outline, o.flattening, p.old_image);
  renderer.render(b.outline, o.flattening, p.new_image);
  return p;
}

// The word as HarfBuzz positions it at one pixel per font unit (unhinted), so that its advances and
// offsets are the font's own numbers, free of the rounding to 1/64 px at text sizes.
std::vector<GlyphPosition> shape_in_units(Font& font, const std::u32string& text) {
  TextOptions t;
  t.size_px = std::clamp<double>(font.metrics().units_per_em, kMinPixelSize, kMaxPixelSize);
  std::vector<GlyphPosition> out = shape_text(font, text, t);
  const double units = font.metrics().units_per_em / t.size_px;
  for (GlyphPosition& p : out) p.x_advance *= units, p.y_advance *= units, p.x_offset *= units, p.y_offset *= units;
  return out;
}

// The glyph's own advance (hmtx, HVAR), font units.
double own_advance(Font& font, unsigned glyph) {
  font.load_unscaled(glyph);
  return font.unscaled_advance_lsb().first;
}

WordDiff diff_word(Font& old_font, Font& new_font, const GlyphTable& old_table, const GlyphTable& new_table, const std::u32string& text,
                   const FontDiffOptions& o) {
  WordDiff w;
  w.text = text;
  const std::vector<GlyphPosition> a = shape_in_units(old_font, text), b = shape_in_units(new_font, text);
  w.old_glyphs = static_cast<int>(a.size());
  w.new_glyphs = static_cast<int>(b.size());
  w.substitution_changed = a.size() != b.size();
  constexpr double kEpsilonUnits = 0.5;  // HarfBuzz rounds positions to 1/64 of a unit here
  for (std::size_t i = 0; i < a.size() && !w.substitution_changed; ++i) {
    if (old_table.glyphs.at(a[i].glyph).name != new_table.glyphs.at(b[i].glyph).name || a[i].cluster != b[i].cluster) {
      w.substitution_changed = true;
      break;
    }
    // Kerning: the part of the advance that is not the glyph's own, changed.
    const double kern_a = a[i].x_advance - own_advance(old_font, a[i].glyph), kern_b = b[i].x_advance - own_advance(new_font, b[i].glyph);
    if (std::abs(kern_a - kern_b) > kEpsilonUnits) ++w.kerning_changes;
    if (std::abs(a[i].x_offset - b[i].x_offset) > kEpsilonUnits || std::abs(a[i].y_offset - b[i].y_offset) > kEpsilonUnits) ++w.mark_changes;
  }
  if (w.substitution_changed) w.kerning_changes = w.mark_changes = 0;  // positions of other glyphs do not compare
  const DiffPictures p = render_word_pair(old_font, new_font, text, o);
  w.render = diff_stats(p.old_image, p.new_image);
  w.render_changed = past_thresholds(w.render, o);
  return w;
}

}  // namespace

DiffPictures glyph_pictures(Font& old_font, Font& new_font, unsigned old_glyph, unsigned new_glyph, double size_px,
                            const FontDiffOptions& options) {
  PairRenderer r;
  r.render(old_font, new_font, old_glyph, new_glyph, size_px, options);
  return std::move(r.pictures);
}

DiffPictures word_pictures(Font& old_font, Font& new_font, const std::u32string& text, const FontDiffOptions& options) {
  return render_word_pair(old_font, new_font, text, options);
}

FontDiffReport diff_fonts(Font& old_font, Font& new_font, const FontDiffOptions& o,
                          const std::function<void(std::size_t, std::size_t)>& progress) {
  if (&old_font == &new_font) throw Error("diff_fonts needs two Font objects (open the font twice to compare it with itself)");
  FontDiffReport r;
  r.old_label = old_font.name() + " (" + old_font.instance_label() + ")";
  r.new_label = new_font.name() + " (" + new_font.instance_label() + ")";
  r.old_glyph_count = old_font.num_glyphs();
  r.new_glyph_count = new_font.num_glyphs();
  const GlyphTable a(old_font), b(new_font);
  r.matched_by_name = a.named && b.named;
  const auto pairs = pair_glyphs(a, b, r.matched_by_name);
  std::vector<bool> a_paired(a.glyphs.size()), b_paired(b.glyphs.size());
  for (const auto& [ga, gb] : pairs) a_paired[ga] = b_paired[gb] = true;
  for (const DiffGlyphRef& g : a.glyphs)
    if (!a_paired[g.glyph]) r.removed.push_back(g);
  for (const DiffGlyphRef& g : b.glyphs)
    if (!b_paired[g.glyph]) r.added.push_back(g);
  for (const auto& [u, ga] : a.cmap) {
    const auto it = b.cmap.find(u);
    if (it == b.cmap.end()) {
      r.removed_codepoints.push_back(u);
    } else {
      const std::string old_name = ga < a.glyphs.size() ? a.glyphs[ga].name : "#" + std::to_string(ga);
      const std::string new_name = it->second < b.glyphs.size() ? b.glyphs[it->second].name : "#" + std::to_string(it->second);
      if (!std::binary_search(pairs.begin(), pairs.end(), std::make_pair(ga, it->second)))  // pairs are sorted
        r.remapped.push_back({u, old_name, new_name});
    }
  }
  for (const auto& [u, gb] : b.cmap)
    if (!a.cmap.count(u)) r.added_codepoints.push_back(u);

  PairRenderer renderer;
  const std::size_t total = pairs.size() + 1;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto [ga, gb] = pairs[k];
    GlyphDiff d;
    d.old_glyph = a.glyphs[ga];
    d.new_glyph = b.glyphs[gb];
    ++r.glyphs_compared;
    const std::optional<UnscaledOutline> ua = try_unscaled_outline(old_font, ga, a), ub = try_unscaled_outline(new_font, gb, b);
    if (!ua && !ub) {  // broken in both fonts alike: nothing to compare, and nothing changed
      ++r.unloadable_in_both;
      continue;
    }
    try {
      if (!ua || !ub) throw Error("a glyph only one font can load");
      compare_outlines(*ua, *ub, d);
      for (const double px : o.sizes) {
        try {
          renderer.render(old_font, new_font, ga, gb, px, o);
        } catch (const Error&) {
          if (renderable(old_font, ga, px, o.old_hinting) || renderable(new_font, gb, px, o.new_hinting)) throw;
          d.renders.emplace_back();  // neither can be drawn at this size: the same nothing
          continue;
        }
        d.renders.push_back(diff_stats(renderer.pictures.old_image, renderer.pictures.new_image));
        d.render_changed |= past_thresholds(d.renders.back(), o);
      }
    } catch (const Error&) {
      ++r.failed_glyphs;
      d.renders.clear();
      d.outline_changed = true;  // one of them cannot be loaded or drawn: listed, with no pictures
    }
    bool any_pixel = false;
    for (const DiffStats& s : d.renders) any_pixel |= s.max_diff > 0;
    if (d.outline_changed || d.metrics_changed || any_pixel) r.changed.push_back(std::move(d));
    if (progress && k % 64 == 0) progress(k, total);
  }
  std::stable_sort(r.changed.begin(), r.changed.end(), [](const GlyphDiff& x, const GlyphDiff& y) { return x.max_levels() > y.max_levels(); });

  std::vector<std::pair<std::string, std::u32string>> words;
  if (o.words.empty()) {
    for (ScriptWord& w : builtin_words(old_font, new_font)) words.emplace_back(std::move(w.script), std::move(w.text));
  } else {
    for (const std::u32string& w : o.words) words.emplace_back("", w);
  }
  for (const auto& [script, text] : words) {
    try {
      WordDiff w = diff_word(old_font, new_font, a, b, text, o);
      w.script = script;
      r.words.push_back(std::move(w));
    } catch (const Error&) {
      ++r.failed_words;  // a text too large to lay out, in either font
    }
  }
  std::stable_sort(r.words.begin(), r.words.end(), [](const WordDiff& x, const WordDiff& y) {
    return std::make_pair(x.changed(), x.render.max_diff) > std::make_pair(y.changed(), y.render.max_diff);
  });
  if (progress) progress(total, total);
  return r;
}

}  // namespace glyphscan
