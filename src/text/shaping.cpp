#include "text/shaping.hpp"

#include <hb-ft.h>
#include <unicode/uchar.h>
#include <unicode/uscript.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "glyphscan/font/freetype.hpp"
#include "glyphscan/font/paint.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/text/bidi.hpp"
#include "glyphscan/text/breaking.hpp"
#include "glyphscan/text/fonts.hpp"

namespace glyphscan {

double advance_sum(const std::vector<ShapedGlyph>& glyphs) {
  double w = 0;
  for (const ShapedGlyph& g : glyphs) w += g.advance;
  return w;
}

HbFont::HbFont(Font& f, Hinting hinting) {
  if (!f.has_outlines()) {
    // Colour bitmaps: FreeType's face is set to a strike, not to the size; HarfBuzz's own metrics scale
    // the advances to the size.
    hb_face_t* face = hb_ft_face_create_referenced(f.face());
    font = hb_font_create(face);
    hb_face_destroy(face);
    const int scale = static_cast<int>(std::lround(f.pixel_size() * 64));
    hb_font_set_scale(font, scale, scale);
    return;
  }
  font = hb_ft_font_create_referenced(f.face());
  hb_ft_font_set_load_flags(font, FT_LOAD_NO_BITMAP | (hinting == Hinting::None ? FT_LOAD_NO_HINTING
                                                        : hinting == Hinting::Light ? FT_LOAD_TARGET_LIGHT
                                                                                    : FT_LOAD_TARGET_NORMAL));
}

HbFont::~HbFont() { hb_font_destroy(font); }

namespace {

std::vector<hb_feature_t> parse_features(const std::string& text) {
  std::vector<hb_feature_t> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) continue;
    hb_feature_t f;
    if (!hb_feature_from_string(item.c_str(), static_cast<int>(item.size()), &f))
      throw Error("--features: '" + item + "' is not a HarfBuzz feature (like -liga, kern, +smcp or ss01=1)");
    out.push_back(f);
  }
  return out;
}

bool is_control(char32_t c) { return c < 0x20 || (c >= 0x7F && c <= 0x9F); }

}  // namespace

Shaper::Shaper(std::vector<Font>& fonts, const TextOptions& o) : fonts_(fonts), options_(o), features_(parse_features(o.features)) {
  if (fonts_.empty()) throw Error("no font to set the text in");
  if (fonts_.size() > kMaxFonts) throw Error("too many fonts (the limit is " + std::to_string(kMaxFonts) + ")");
  for (Font& font : fonts_) {
    font.set_pixel_size(o.size_px);
    hb_.push_back(std::make_unique<HbFont>(font, o.hinting));
  }
  // HarfBuzz makes its language objects on first use and publishes them with atomics of its own; made here,
  // before any worker thread starts, they are plainly shared (ThreadSanitizer saw the lazy first use race).
  hb_language_get_default();
  if (!o.language.empty()) hb_language_from_string(o.language.c_str(), -1);
  if (o.direction == "btt")
    throw Error("--direction btt: no script is written bottom to top; vertical text is ttb (columns from the right)");
  if (!o.direction.empty() && o.direction != "ltr" && o.direction != "rtl" && o.direction != "ttb")
    throw Error("--direction: '" + o.direction + "' is not one of ltr, rtl, ttb");
  if (!o.script.empty() && hb_script_from_string(o.script.c_str(), -1) == HB_SCRIPT_UNKNOWN)
    throw Error("--script: '" + o.script + "' is not an ISO 15924 script tag (like Latn, Arab, Hebr)");
}

std::vector<GlyphPosition> Shaper::shape_in_first_font(const std::u32string& text) {
  std::unique_ptr<hb_buffer_t, decltype(&hb_buffer_destroy)> buffer(hb_buffer_create(), hb_buffer_destroy);
  hb_buffer_t* b = buffer.get();
  const int n = static_cast<int>(text.size());
  hb_buffer_add_utf32(b, reinterpret_cast<const std::uint32_t*>(text.data()), n, 0, n);
  if (!options_.direction.empty()) hb_buffer_set_direction(b, hb_direction_from_string(options_.direction.c_str(), -1));
  if (!options_.script.empty()) hb_buffer_set_script(b, hb_script_from_string(options_.script.c_str(), -1));
  if (!options_.language.empty()) hb_buffer_set_language(b, hb_language_from_string(options_.language.c_str(), -1));
  hb_buffer_guess_segment_properties(b);
  hb_shape(hb_[0]->font, b, features_.data(), static_cast<unsigned>(features_.size()));
  unsigned count = 0;
  const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(b, &count);
  const hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(b, &count);
  std::vector<GlyphPosition> out(count);
  for (unsigned i = 0; i < count; ++i)
    out[i] = {info[i].codepoint, info[i].cluster, pos[i].x_advance / 64.0, pos[i].y_advance / 64.0, pos[i].x_offset / 64.0,
              pos[i].y_offset / 64.0};
  return out;
}

std::vector<GlyphPosition> shape_text(Font& font, const std::u32string& text, const TextOptions& options) {
  if (text.size() > kMaxParagraphChars)
    throw Error("text of " + std::to_string(text.size()) + " characters is past the " + std::to_string(kMaxParagraphChars) +
                " HarfBuzz shapes as one buffer");
  std::vector<Font> one;
  one.push_back(font.clone());
  Shaper shaper(one, options);
  return shaper.shape_in_first_font(text);
}

// The first tab stop after x: every options.tab_width advances of the first font's space.
double Shaper::next_tab_stop(double x) {
  if (tab_px_ < 0) {
    const hb_codepoint_t space = fonts_[0].glyph_index(U' ');
    tab_px_ = options_.tab_width * hb_font_get_glyph_h_advance(hb_[0]->font, space) / 64.0;
  }
  if (!(tab_px_ > 0)) return x;
  return tab_px_ * (std::floor(x / tab_px_ + 1e-9) + 1);
}

namespace {

bool common_script(char32_t c) {
  UErrorCode status = U_ZERO_ERROR;
  const UScriptCode script = uscript_getScript(static_cast<UChar32>(c), &status);
  return script == USCRIPT_COMMON || script == USCRIPT_INHERITED;
}

}  // namespace

// Whether font f's vert feature turns the character into a vertical form: shaped alone top to bottom, its
// glyph is another than the one its character map gives. Remembered per font and character.
bool Shaper::has_vertical_form(int f, char32_t c) {
  const auto [at, fresh] = vertical_forms_.try_emplace({f, c}, false);
  if (!fresh) return at->second;
  const unsigned nominal = fonts_[static_cast<std::size_t>(f)].glyph_index(c);
  if (nominal == 0) return false;
  std::unique_ptr<hb_buffer_t, decltype(&hb_buffer_destroy)> buffer(hb_buffer_create(), hb_buffer_destroy);
  const std::uint32_t one = static_cast<std::uint32_t>(c);
  hb_buffer_add_utf32(buffer.get(), &one, 1, 0, 1);
  hb_buffer_set_direction(buffer.get(), HB_DIRECTION_TTB);
  hb_buffer_guess_segment_properties(buffer.get());
  hb_shape(hb_[static_cast<std::size_t>(f)]->font, buffer.get(), features_.data(), static_cast<unsigned>(features_.size()));
  unsigned count = 0;
  const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buffer.get(), &count);
  at->second = count == 1 && info[0].codepoint != nominal;
  return at->second;
}

// The font of the letters before text[at] in its paragraph: the first font that has the nearest character
// of a script of its own (within kRunLookback characters); -1 when there is none.
int Shaper::run_font(const std::u32string& text, std::size_t at) {
  constexpr std::size_t kRunLookback = 64;
  for (std::size_t k = at, steps = 0; k-- > 0 && steps < kRunLookback; ++steps) {
    if (text[k] == U'\n' || text[k] == U'\r') break;
    if (common_script(text[k])) continue;
    for (std::size_t f = 0; f < fonts_.size(); ++f)
      if (fonts_[f].glyph_index(text[k]) != 0) return static_cast<int>(f);
    return -1;
  }
  return -1;
}

std::vector<ShapedGlyph> Shaper::shape(const std::u32string& text, std::size_t begin, std::size_t end, bool count_missing) {
  const std::size_t n = end - begin;
  std::vector<ShapedGlyph> out;
  right_to_left = options_.direction == "rtl";
  if (n == 0) return out;
  const BidiLevels bidi = bidi_levels(std::u32string_view(text).substr(begin, n), options_.direction);
  right_to_left = bidi.right_to_left;
  // Fonts by whole grapheme cluster (UAX #29), so that an emoji sequence (✌🏿, 1⃣, ❤‍🔥) or a letter with
  // its marks comes from one font, as pango and Chrome choose: an emoji from the first font that has the
  // whole cluster in colour, else the first font that has the whole cluster; spaces and punctuation
  // (Unicode's Common and Inherited scripts) from the font of the letters before them in the paragraph
  // when it has them, as pango's runs take them (Hindi's spaces are the Devanagari font's, not the first
  // font's); else character by character, the first font that has it.
  const std::u32string piece(text, begin, n);
  // Below U+0300 (no combining marks, no keycap or emoji sequence) every character is a cluster of its own
  // and none is an emoji: most Latin text, spared ICU's grapheme breaking.
  const bool plain = std::all_of(piece.begin(), piece.end(), [](char32_t c) { return c < 0x300; });
  const std::vector<bool> starts = plain ? std::vector<bool>(n, true) : grapheme_starts(piece);
  const std::vector<bool> emoji = plain ? std::vector<bool>(n, false) : emoji_presentation(piece, starts);
  auto covers = [&](std::size_t f, std::size_t from, std::size_t to, bool color) {
    for (std::size_t k = from; k < to; ++k) {
      const char32_t c = piece[k];
      if (needs_no_glyph(c)) continue;
      const unsigned g = fonts_[f].glyph_index(c);
      if (g == 0 || (color && k == from && !has_color_glyph(fonts_[f], g))) return false;
    }
    return true;
  };
  std::vector<int> font_of(n, 0);
  for (std::size_t i = 0; i < n;) {
    std::size_t end = i + 1;
    while (end < n && !starts[end]) ++end;
    int chosen = -1;
    if (emoji[i])
      for (std::size_t f = 0; f < fonts_.size() && chosen < 0; ++f)
        if (covers(f, i, end, true)) chosen = static_cast<int>(f);
    if (chosen < 0 && !emoji[i] && common_script(piece[i]))
      if (const int run = run_font(text, begin + i); run >= 0 && covers(static_cast<std::size_t>(run), i, end, false)) chosen = run;
    for (std::size_t f = 0; f < fonts_.size() && chosen < 0; ++f)
      if (covers(f, i, end, false)) chosen = static_cast<int>(f);
    if (chosen >= 0) {
      for (std::size_t k = i; k < end; ++k) font_of[k] = chosen;
    } else {
      // No font has the whole cluster: each character from the first font that has it; marks and
      // controls that no font has stay with the character before them.
      for (std::size_t k = i; k < end; ++k) {
        const char32_t c = piece[k];
        int one = -1;
        if (k > i && continues_cluster(c) && (needs_no_glyph(c) || fonts_[static_cast<std::size_t>(font_of[k - 1])].glyph_index(c) != 0))
          one = font_of[k - 1];
        for (std::size_t f = 0; f < fonts_.size() && one < 0; ++f)
          if (fonts_[f].glyph_index(c) != 0) one = static_cast<int>(f);
        if (one < 0) {
          if (!needs_no_glyph(c) && count_missing) ++missing;
          one = k ? font_of[k - 1] : 0;
        }
        font_of[k] = one;
      }
    }
    i = end;
  }
  // In vertical text, UAX #50: characters of orientation R (Latin, Arabic) are set sideways, U and Tu
  // (CJK; the transformed ones through the fonts' vert forms) upright, and Tr (brackets, the long vowel
  // mark, dashes, ellipses: 「」ー〜…) upright in the font's vert form when it has one, else sideways, as
  // pango sets them.
  const bool vertical = options_.direction == "ttb";
  std::vector<bool> sideways(n, false);
  if (vertical)
    for (std::size_t i = 0; i < n; ++i) {
      const char32_t c = text[begin + i];
      const auto orientation = u_getIntPropertyValue(static_cast<UChar32>(c), UCHAR_VERTICAL_ORIENTATION);
      sideways[i] = (orientation == U_VO_ROTATED || (orientation == U_VO_TRANSFORMED_ROTATED && !has_vertical_form(font_of[i], c))) &&
                    !(i && continues_cluster(c) && !sideways[i - 1]);
    }
  std::vector<BidiRun> runs;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && bidi.levels[j] == bidi.levels[i] && font_of[j] == font_of[i] && sideways[j] == sideways[i]) ++j;
    runs.push_back({i, j, bidi.levels[i]});
    i = j;
  }
  reorder_runs(runs);
  hb_buffer_t* buf = hb_buffer_create();
  for (const BidiRun& r : runs) {
    const bool upright = vertical && !sideways[r.begin];
    hb_buffer_clear_contents(buf);
    hb_buffer_add_utf32(buf, reinterpret_cast<const std::uint32_t*>(text.data()), static_cast<int>(text.size()),
                        static_cast<unsigned>(begin + r.begin), static_cast<int>(r.end - r.begin));
    hb_buffer_set_direction(buf, upright ? HB_DIRECTION_TTB : r.level % 2 ? HB_DIRECTION_RTL : HB_DIRECTION_LTR);
    if (!options_.script.empty()) hb_buffer_set_script(buf, hb_script_from_string(options_.script.c_str(), -1));
    if (!options_.language.empty()) hb_buffer_set_language(buf, hb_language_from_string(options_.language.c_str(), -1));
    hb_buffer_guess_segment_properties(buf);
    const int f = font_of[r.begin];
    hb_shape(hb_[f]->font, buf, features_.data(), static_cast<unsigned>(features_.size()));
    unsigned count = 0;
    const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buf, &count);
    const hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buf, &count);
    // Upright in a column, the advance is HarfBuzz's downward y advance; sideways, the horizontal one.
    for (unsigned g = 0; g < count; ++g)
      out.push_back({f, info[g].codepoint, (upright ? -pos[g].y_advance : pos[g].x_advance) / 64.0, pos[g].x_offset / 64.0,
                     pos[g].y_offset / 64.0, info[g].cluster, vertical && !upright});
  }
  hb_buffer_destroy(buf);
  // A tab advances the pen to the next tab stop from the line's start; other control characters take no
  // room. Both draw nothing: they become the font's space glyph.
  double x = 0;
  for (ShapedGlyph& g : out) {
    const char32_t c = text[g.cluster];
    if (c == U'\t' || is_control(c)) {
      g.glyph = fonts_[g.font].glyph_index(U' ');
      g.x_offset = g.y_offset = 0;
      g.advance = c == U'\t' ? next_tab_stop(x) - x : 0;
      if (c != U'\t' && count_missing) ++controls;
    }
    x += g.advance;
  }
  return out;
}

}  // namespace glyphscan
