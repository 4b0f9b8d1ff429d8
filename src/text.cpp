#include "glyphscan/text.hpp"

#include <fribidi.h>
#include <fontconfig/fontconfig.h>
#include <hb-ft.h>
#include <hb.h>
#include <linebreak.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <sstream>
#include <unordered_map>

#include FT_MULTIPLE_MASTERS_H

#include "glyphscan/error.hpp"
#include "glyphscan/freetype_raster.hpp"
#include "glyphscan/parallel.hpp"
#include "glyphscan/raster.hpp"
#include "glyphscan/utf8.hpp"

namespace glyphscan {

Rgba parse_color(const std::string& text) {
  if (text == "none") return {0, 0, 0, 0};
  auto bad = [&] { return Error("colour '" + text + "' is not #rgb, #rrggbb, #rrggbbaa or none"); };
  if (text.empty() || text[0] != '#') throw bad();
  std::string hex = text.substr(1);
  for (char c : hex)
    if (!std::isxdigit(static_cast<unsigned char>(c))) throw bad();
  if (hex.size() == 3) hex = {hex[0], hex[0], hex[1], hex[1], hex[2], hex[2]};
  if (hex.size() == 6) hex += "ff";
  if (hex.size() != 8) throw bad();
  auto byte = [&](int i) { return static_cast<std::uint8_t>(std::stoi(hex.substr(2 * i, 2), nullptr, 16)); };
  return {byte(0), byte(1), byte(2), byte(3)};
}

double srgb_to_linear(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }
double linear_to_srgb(double v) { return v <= 0.0031308 ? v * 12.92 : 1.055 * std::pow(v, 1 / 2.4) - 0.055; }

std::pair<std::string, int> find_font_family(const std::string& family) {
  FcConfig* config = FcInitLoadConfigAndFonts();
  if (!config) throw Error("--font-family: fontconfig is not available");
  FcPattern* pattern = FcNameParse(reinterpret_cast<const FcChar8*>(family.c_str()));
  FcConfigSubstitute(config, pattern, FcMatchPattern);
  FcDefaultSubstitute(pattern);
  FcResult result = FcResultNoMatch;
  FcPattern* match = FcFontMatch(config, pattern, &result);
  std::string path, matched_family;
  int index = 0;
  if (match) {
    FcChar8* file = nullptr;
    FcChar8* fam = nullptr;
    if (FcPatternGetString(match, FC_FILE, 0, &file) == FcResultMatch) path = reinterpret_cast<const char*>(file);
    if (FcPatternGetString(match, FC_FAMILY, 0, &fam) == FcResultMatch) matched_family = reinterpret_cast<const char*>(fam);
    FcPatternGetInteger(match, FC_INDEX, 0, &index);
    FcPatternDestroy(match);
  }
  FcPatternDestroy(pattern);
  FcConfigDestroy(config);
  if (path.empty()) throw Error("--font-family: no font found for '" + family + "'");
  auto lower = [](std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  const std::string wanted = lower(family.substr(0, family.find(':')));
  if (lower(matched_family).find(wanted) == std::string::npos)
    throw Error("--font-family: no font of family '" + family + "' (fontconfig would substitute '" + matched_family + "')");
  return {path, index};
}

namespace {

constexpr int kMaxFonts = 255;

struct HbFont {
  hb_font_t* font = nullptr;
  explicit HbFont(Font& f, Hinting hinting) {
    font = hb_ft_font_create_referenced(f.face());
    hb_ft_font_set_load_flags(font, FT_LOAD_NO_BITMAP | (hinting == Hinting::None ? FT_LOAD_NO_HINTING
                                                          : hinting == Hinting::Light ? FT_LOAD_TARGET_LIGHT
                                                                                      : FT_LOAD_TARGET_NORMAL));
  }
  ~HbFont() { hb_font_destroy(font); }
  HbFont(const HbFont&) = delete;
  HbFont& operator=(const HbFont&) = delete;
};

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

struct ShapedGlyph {
  int font;
  unsigned glyph;
  double advance, x_offset, y_offset;  // pixels; y offset up
  std::uint32_t cluster;
};

struct Shaper {
  std::vector<Font>& fonts;
  std::vector<std::unique_ptr<HbFont>> hb;
  const TextOptions& options;
  std::vector<hb_feature_t> features;
  int missing = 0;
  int controls = 0;      // control characters met (not drawn)
  bool right_to_left = false;  // the base direction of the text shaped last
  double tab_px = -1;    // the tab stops' spacing, found at the first tab

  Shaper(std::vector<Font>& f, const TextOptions& o) : fonts(f), options(o), features(parse_features(o.features)) {
    if (fonts.empty()) throw Error("no font to set the text in");
    if (fonts.size() > static_cast<std::size_t>(kMaxFonts)) throw Error("too many fonts (the limit is 255)");
    for (Font& font : fonts) {
      font.set_pixel_size(o.size_px);
      hb.push_back(std::make_unique<HbFont>(font, o.hinting));
    }
    for (const std::string& d : {o.direction})
      if (!d.empty() && hb_direction_from_string(d.c_str(), -1) == HB_DIRECTION_INVALID)
        throw Error("--direction: '" + d + "' is not one of ltr, rtl, ttb, btt");
    if (!o.script.empty() && hb_script_from_string(o.script.c_str(), -1) == HB_SCRIPT_UNKNOWN)
      throw Error("--script: '" + o.script + "' is not an ISO 15924 script tag (like Latn, Arab, Hebr)");
  }

  static bool is_control(char32_t c) { return c < 0x20 || (c >= 0x7F && c <= 0x9F); }

  // The first tab stop after x: every options.tab_width advances of the first font's space.
  double next_tab_stop(double x) {
    if (tab_px < 0) {
      const hb_codepoint_t space = fonts[0].glyph_index(U' ');
      tab_px = options.tab_width * hb_font_get_glyph_h_advance(hb[0]->font, space) / 64.0;
    }
    if (!(tab_px > 0)) return x;
    return tab_px * (std::floor(x / tab_px + 1e-9) + 1);
  }

  // The glyphs of text[begin, end) in visual order: bidi levels from FriBiDi, runs of one level and one
  // font shaped by HarfBuzz, runs reordered by rule L2. Clusters are indices into text.
  std::vector<ShapedGlyph> shape(const std::u32string& text, std::size_t begin, std::size_t end, bool count_missing) {
    const std::size_t n = end - begin;
    std::vector<ShapedGlyph> out;
    right_to_left = options.direction == "rtl";
    if (n == 0) return out;
    std::vector<FriBidiCharType> types(n);
    std::vector<FriBidiBracketType> brackets(n);
    std::vector<FriBidiLevel> levels(n);
    const FriBidiChar* chars = reinterpret_cast<const FriBidiChar*>(text.data() + begin);
    fribidi_get_bidi_types(chars, static_cast<FriBidiStrIndex>(n), types.data());
    fribidi_get_bracket_types(chars, static_cast<FriBidiStrIndex>(n), types.data(), brackets.data());
    FriBidiParType base = options.direction == "rtl" ? FRIBIDI_PAR_RTL : options.direction == "ltr" ? FRIBIDI_PAR_LTR : FRIBIDI_PAR_ON;
    if (!fribidi_get_par_embedding_levels_ex(types.data(), brackets.data(), static_cast<FriBidiStrIndex>(n), &base, levels.data()))
      std::fill(levels.begin(), levels.end(), 0);
    right_to_left = base == FRIBIDI_PAR_RTL;
    std::vector<int> font_of(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const char32_t c = text[begin + i];
      int chosen = -1;
      for (std::size_t f = 0; f < fonts.size() && chosen < 0; ++f)
        if (fonts[f].glyph_index(c) != 0) chosen = static_cast<int>(f);
      // Controls and marks that no font has stay with the previous character's font.
      if (chosen < 0) {
        const bool invisible = c < 0x20 || (c >= 0x200B && c <= 0x200F) || c == 0xFEFF;
        if (!invisible && count_missing) ++missing;
        chosen = i ? font_of[i - 1] : 0;
      }
      font_of[i] = chosen;
    }
    struct Run {
      std::size_t a, b;
      FriBidiLevel level;
    };
    std::vector<Run> runs;
    for (std::size_t i = 0; i < n;) {
      std::size_t j = i + 1;
      while (j < n && levels[j] == levels[i] && font_of[j] == font_of[i]) ++j;
      runs.push_back({i, j, levels[i]});
      i = j;
    }
    // L2: from the highest level down to the lowest odd one, reverse every maximal sequence at or above it.
    int hi = 0, lo_odd = 255;
    for (const Run& r : runs) {
      hi = std::max<int>(hi, r.level);
      if (r.level % 2) lo_odd = std::min<int>(lo_odd, r.level);
    }
    for (int level = hi; level >= lo_odd && level > 0; --level)
      for (std::size_t i = 0; i < runs.size();) {
        if (runs[i].level < level) {
          ++i;
          continue;
        }
        std::size_t j = i;
        while (j < runs.size() && runs[j].level >= level) ++j;
        std::reverse(runs.begin() + static_cast<long>(i), runs.begin() + static_cast<long>(j));
        i = j;
      }
    hb_buffer_t* buf = hb_buffer_create();
    for (const Run& r : runs) {
      hb_buffer_clear_contents(buf);
      hb_buffer_add_utf32(buf, reinterpret_cast<const std::uint32_t*>(text.data()), static_cast<int>(text.size()),
                          static_cast<unsigned>(begin + r.a), static_cast<int>(r.b - r.a));
      hb_buffer_set_direction(buf, options.direction == "ttb" || options.direction == "btt"
                                       ? hb_direction_from_string(options.direction.c_str(), -1)
                                       : (r.level % 2 ? HB_DIRECTION_RTL : HB_DIRECTION_LTR));
      if (!options.script.empty()) hb_buffer_set_script(buf, hb_script_from_string(options.script.c_str(), -1));
      if (!options.language.empty()) hb_buffer_set_language(buf, hb_language_from_string(options.language.c_str(), -1));
      hb_buffer_guess_segment_properties(buf);
      const int f = font_of[r.a];
      hb_shape(hb[f]->font, buf, features.data(), static_cast<unsigned>(features.size()));
      unsigned count = 0;
      const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buf, &count);
      const hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buf, &count);
      for (unsigned g = 0; g < count; ++g)
        out.push_back({f, info[g].codepoint, pos[g].x_advance / 64.0, pos[g].x_offset / 64.0, pos[g].y_offset / 64.0, info[g].cluster});
    }
    hb_buffer_destroy(buf);
    // A tab advances the pen to the next tab stop from the line's start; other control characters take no
    // room. Both draw nothing: they become the font's space glyph.
    double x = 0;
    for (ShapedGlyph& g : out) {
      const char32_t c = text[g.cluster];
      if (c == U'\t' || is_control(c)) {
        g.glyph = fonts[g.font].glyph_index(U' ');
        g.x_offset = g.y_offset = 0;
        g.advance = c == U'\t' ? next_tab_stop(x) - x : 0;
        if (c != U'\t' && count_missing) ++controls;
      }
      x += g.advance;
    }
    return out;
  }
};

double advance_sum(const std::vector<ShapedGlyph>& g) {
  double w = 0;
  for (const ShapedGlyph& s : g) w += s.advance;
  return w;
}

bool is_space(char32_t c) { return c == ' ' || c == '\t' || c == 0x3000 || c == 0xA0; }

// Break opportunities of one paragraph. libunibreak (1.1 in Debian 12) uses U+FFFF as its end-of-string
// sentinel and asserts if it meets one inside the text, so the noncharacter is handed to it as U+FFFD,
// which breaks the same way (class AI/XX both resolve to AL).
void set_line_breaks(std::u32string paragraph, const std::string& language, std::vector<char>& brks) {
  std::replace(paragraph.begin(), paragraph.end(), U'\uFFFF', U'\uFFFD');
  // libunibreak 1.1 knows the regional indicators' class (RI) but has no row for it in its pair table,
  // and asserts: a flag's two indicators are given a letter's class (AL) instead, so that they stay
  // together (two flags in a row then do too).
  for (char32_t& c : paragraph)
    if (c >= 0x1F1E6 && c <= 0x1F1FF) c = U'A';
  set_linebreaks_utf32(reinterpret_cast<const utf32_t*>(paragraph.data()), paragraph.size(), language.empty() ? nullptr : language.c_str(), brks.data());
}

}  // namespace

std::size_t line_end_length(const std::u32string& text, std::size_t i) {
  const char32_t c = text[i];
  if (c == U'\r') return i + 1 < text.size() && text[i + 1] == U'\n' ? 2 : 1;
  return c == U'\n' || c == 0x0B || c == 0x0C || c == 0x85 || c == 0x2028 || c == 0x2029 ? 1 : 0;
}

std::u32string stream_safe(const std::u32string& text) {
  hb_unicode_funcs_t* unicode = hb_unicode_funcs_get_default();
  std::u32string out;
  out.reserve(text.size());
  int run = 0, marks = 0;  // non-starters in a row, combining marks in a row
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char32_t c = text[i];
    const hb_unicode_general_category_t category = hb_unicode_general_category(unicode, c);
    const bool mark = category == HB_UNICODE_GENERAL_CATEGORY_NON_SPACING_MARK ||
                      category == HB_UNICODE_GENERAL_CATEGORY_SPACING_MARK || category == HB_UNICODE_GENERAL_CATEGORY_ENCLOSING_MARK;
    marks = mark ? marks + 1 : 0;
    if (marks > kMaxMarksInRow)
      throw Error("text has more than " + std::to_string(kMaxMarksInRow) + " combining marks in a row, from character " +
                  std::to_string(i + 1 - marks) + " (the limit kMaxMarksInRow)");
    if (hb_unicode_combining_class(unicode, c) == HB_UNICODE_COMBINING_CLASS_NOT_REORDERED) {
      run = 0;
    } else if (++run > kMaxNonStarters) {
      out.push_back(U'\u034F');
      run = 1;
    }
    out.push_back(c);
  }
  return out;
}

// The text's canvas for `lines` lines, the widest `widest` px, refused when it cannot be a PNG. With
// `at_least`, more lines are still to come and the message says so.
std::pair<double, double> text_canvas(const TextOptions& o, double spacing, std::size_t lines, double widest, bool at_least) {
  const double w = std::ceil(o.width.value_or(widest) + o.margin[1] + o.margin[3]);
  const double h = std::ceil(static_cast<double>(lines) * spacing + o.margin[0] + o.margin[2]);
  char size[64];
  std::snprintf(size, sizeof size, "%s%.0fx%.0f", at_least ? "at least " : "", w, h);
  if (!(w <= static_cast<double>(kMaxCanvasSide)) || !(h <= static_cast<double>(kMaxCanvasSide)))
    throw Error(std::string("the text's canvas, ") + size + " px, is over the limit of " + std::to_string(kMaxCanvasSide) +
                " pixels per side (libpng's limit for a PNG)");
  if (!(w * h <= static_cast<double>(kMaxCanvasPixels)))
    throw Error(std::string("the text's canvas, ") + size + " px, is over the pixel budget of " + std::to_string(kMaxCanvasPixels) + " pixels");
  return {w, h};
}

TextLayout layout_text(std::vector<Font>& fonts, const std::u32string& input, const TextOptions& o) {
  if (input.size() > kMaxTextChars)
    throw Error("text has " + std::to_string(input.size()) + " characters, over the limit of " + std::to_string(kMaxTextChars) +
                " (kMaxTextChars)");
  const std::u32string text = stream_safe(input);
  if (!(o.size_px >= kMinPixelSize && o.size_px <= kMaxPixelSize))
    throw Error("text size " + std::to_string(o.size_px) + " px is out of range");
  if (!(o.line_height > 0 && o.line_height <= 100)) throw Error("--line-height must be above 0 and at most 100");
  if (o.width && !(*o.width >= 1)) throw Error("--width must be at least 1 px");
  Shaper shaper(fonts, o);  // also checks the options, before any thread starts
  const FT_Size_Metrics& m = fonts[0].face()->size->metrics;
  const double ascender = m.ascender / 64.0, spacing = m.height / 64.0 * o.line_height;
  static std::once_flag once;
  std::call_once(once, [] { init_linebreak(); });

  // Paragraphs, from newlines: each is wrapped and shaped on its own, so long texts are shaped in parallel.
  std::vector<std::pair<std::size_t, std::size_t>> paragraphs;
  for (std::size_t p = 0;;) {
    std::size_t e = p, length = 0;
    while (e < text.size() && (length = line_end_length(text, e)) == 0) ++e;
    if (e - p > kMaxParagraphChars)
      throw Error("paragraph " + std::to_string(paragraphs.size() + 1) + " (from character " + std::to_string(p + 1) + ") has " +
                  std::to_string(e - p) + " characters, over the limit of " + std::to_string(kMaxParagraphChars) +
                  " (kMaxParagraphChars; a line end starts a new paragraph)");
    paragraphs.emplace_back(p, e);
    if (e == text.size()) break;
    p = e + length;
  }
  // Lines laid out so far, from any thread, and the widest: the canvas is refused as soon as they overflow it.
  std::atomic<std::size_t> lines_so_far{0}, paragraphs_begun{0};
  std::atomic<double> widest_so_far{0};
  if (!o.canvas) text_canvas(o, spacing, paragraphs.size(), 0, paragraphs.size() > 1);
  struct Paragraph {
    std::vector<std::vector<ShapedGlyph>> lines;
    std::vector<bool> right_to_left;  // each line's base direction
    int missing = 0, controls = 0;
  };
  std::vector<Paragraph> laid(paragraphs.size());
  auto lay_out = [&](Shaper& sh, std::size_t k) {
    const auto [p, line_end] = paragraphs[k];
    const int missing_before = sh.missing, controls_before = sh.controls;
    auto add_line = [&](std::size_t a, std::size_t b) {
      laid[k].lines.push_back(sh.shape(text, a, b, true));
      laid[k].right_to_left.push_back(sh.right_to_left);
      if (o.canvas) return;  // a canvas of the user's: the text is cut to it
      const double width = advance_sum(laid[k].lines.back());
      double widest = widest_so_far.load();
      while (width > widest && !widest_so_far.compare_exchange_weak(widest, width)) {
      }
      // Each paragraph has at least one line: the ones not begun yet count too.
      const std::size_t begun = laid[k].lines.size() == 1 ? paragraphs_begun.fetch_add(1) + 1 : paragraphs_begun.load();
      const std::size_t lines = lines_so_far.fetch_add(1) + 1;
      text_canvas(o, spacing, lines + (paragraphs.size() - std::min(begun, paragraphs.size())), std::max(width, widest), true);
    };
    if (!o.width || line_end == p) {
      add_line(p, line_end);
    } else {
      // Advance of each character (a ligature's goes to its first), from shaping the paragraph.
      const std::size_t n = line_end - p;
      std::vector<double> adv(n, 0);
      for (const ShapedGlyph& g : sh.shape(text, p, line_end, false)) adv[g.cluster - p] += g.advance;
      std::vector<char> brks(n);
      set_line_breaks(text.substr(p, n), o.language, brks);
      std::size_t start = 0;
      while (start < n) {
        double w = 0;
        std::size_t last_break = 0, i = start;
        for (; i < n; ++i) {
          if (!is_space(text[p + i]) && w + adv[i] > *o.width && i > start) break;
          w += adv[i];
          if (brks[i] == LINEBREAK_ALLOWBREAK) last_break = i + 1;
        }
        std::size_t cut = i;
        if (i < n && last_break > start) cut = last_break;  // else a word longer than the width breaks where it must
        std::size_t trimmed = cut;
        while (trimmed > start && is_space(text[p + trimmed - 1])) --trimmed;
        add_line(p + start, p + trimmed);
        start = cut;
        while (start < n && is_space(text[p + start])) ++start;  // a wrapped line does not start with spaces
      }
    }
    laid[k].missing = sh.missing - missing_before;
    laid[k].controls = sh.controls - controls_before;
  };
  if (o.jobs <= 1 || text.size() < kParallelTextChars || paragraphs.size() < 2) {
    for (std::size_t k = 0; k < paragraphs.size(); ++k) lay_out(shaper, k);
  } else {
    parallel_for_workers(paragraphs.size(), o.jobs, [&]() -> std::function<void(std::size_t)> {
      // FreeType faces (and HarfBuzz fonts on them) are not shareable between threads: each thread shapes
      // with its own clones, which keep the size and the variation coordinates.
      struct Local {
        std::vector<Font> fonts;
        std::unique_ptr<Shaper> shaper;
      };
      auto local = std::make_shared<Local>();
      for (const Font& f : fonts) local->fonts.push_back(f.clone());
      local->shaper = std::make_unique<Shaper>(local->fonts, o);
      return [local, &lay_out](std::size_t k) { lay_out(*local->shaper, k); };
    });
  }

  TextLayout layout;
  layout.line_spacing = spacing;
  std::vector<std::vector<ShapedGlyph>> shaped;
  std::vector<bool> right_to_left;
  double box = o.width.value_or(0);
  for (Paragraph& para : laid) {
    layout.missing += para.missing;
    layout.controls += para.controls;
    for (std::size_t l = 0; l < para.lines.size(); ++l) {
      layout.line_widths.push_back(advance_sum(para.lines[l]));
      if (!o.width) box = std::max(box, layout.line_widths.back());
      shaped.push_back(std::move(para.lines[l]));
      right_to_left.push_back(para.right_to_left[l]);
    }
  }
  const double left = o.margin[3], top = o.margin[0];
  if (o.canvas) {
    layout.width = o.canvas->first;
    layout.height = o.canvas->second;
    if (!o.width) box = layout.width - o.margin[1] - o.margin[3];
  } else {
    const auto [w, h] = text_canvas(o, spacing, shaped.size(), box, false);
    layout.width = std::max(1, static_cast<int>(w));
    layout.height = std::max(1, static_cast<int>(h));
  }
  check_canvas_size(layout.width, layout.height);
  for (std::size_t l = 0; l < shaped.size(); ++l) {
    const double slack = box - layout.line_widths[l];
    // Start and end follow the line's base direction: a right-to-left paragraph starts at the right.
    Align align = o.align;
    if (align == Align::Start) align = right_to_left[l] ? Align::Right : Align::Left;
    if (align == Align::End) align = right_to_left[l] ? Align::Left : Align::Right;
    const double x0 = left + (align == Align::Left ? 0 : align == Align::Center ? slack / 2 : slack);
    layout.line_x.push_back(x0);
    double x = x0;
    const double baseline = top + ascender + l * spacing;
    for (const ShapedGlyph& g : shaped[l]) {
      layout.glyphs.push_back({g.font, g.glyph, x + g.x_offset, baseline - g.y_offset, g.cluster});
      x += g.advance;
    }
    std::vector<ShapedGlyph>().swap(shaped[l]);  // placed: its memory goes back before the next line's is needed
  }
  return layout;
}

TextImage render_text(std::vector<Font>& fonts, const TextLayout& layout, const TextOptions& o) {
  if (o.subpixel < 1 || o.subpixel > 64) throw Error("--subpixel must be 1 to 64");
  TextImage out;
  out.coverage.resize(layout.width, layout.height);  // uncleared: each band below clears its rows first
  struct Cached {
    GrayImage bitmap;
    int left = 0, top = 0;  // canvas offset of the bitmap from the glyph's whole-pixel pen position
  };
  std::unordered_map<std::uint64_t, Cached> cache;  // node-based: the stamps' pointers stay valid
  // Where each glyph's bitmap goes, filed under every band of kBandRows canvas rows it touches.
  struct Stamp {
    const GrayImage* bitmap;
    std::int64_t x0, y0;
  };
  constexpr int kBandRows = 64;
  std::vector<std::vector<Stamp>> bands(static_cast<std::size_t>((layout.height + kBandRows - 1) / kBandRows));
  Outline outline;
  Renderer renderer;
  for (Font& f : fonts) f.set_pixel_size(o.size_px);
  const int n = o.subpixel;
  for (const PlacedGlyph& g : layout.glyphs) {
    // The pen's whole pixel and its sub-pixel phase (rounded to 1/n px) in x and y.
    const double sx = std::round(g.x * n), sy = std::round(g.y * n);
    if (!std::isfinite(sx) || std::fabs(sx) > kMaxCoordinatePx * n || std::fabs(sy) > kMaxCoordinatePx * n) continue;
    const auto ix = static_cast<std::int64_t>(std::floor(sx / n)), iy = static_cast<std::int64_t>(std::floor(sy / n));
    const int px = static_cast<int>(static_cast<std::int64_t>(sx) - ix * n), py = static_cast<int>(static_cast<std::int64_t>(sy) - iy * n);
    const std::uint64_t key = (std::uint64_t(g.font) << 56) | (std::uint64_t(g.glyph) << 16) | (std::uint64_t(px) << 8) | std::uint64_t(py);
    auto it = cache.find(key);
    if (it == cache.end()) {
      Cached c;
      // A glyph that cannot be loaded or drawn becomes the font's .notdef (and, failing that, nothing),
      // so that one corrupt glyph costs its own place, not the text; the caller warns.
      auto draw = [&](unsigned glyph) {
      FT_Outline& ft = fonts[g.font].load_outline(glyph, o.hinting);
      if (ft.n_points > 0) {
        Placement place = fit_canvas(ft, 1);
        const std::int64_t ox = place.origin.x64 / 64, oy = place.origin.y64 / 64;
        place.origin.x64 += std::llround(64.0 * px / n);
        place.origin.y64 += std::llround(64.0 * py / n);
        c.bitmap.reset(place.width + 1, place.height + 1);
        place.width += 1;
        place.height += 1;
        // Timed apart, so that the engines can be compared on this workload: the rest is the same for both.
        const auto start = std::chrono::steady_clock::now();
        if (o.engine == Engine::FreeType) {
          freetype_render(fonts[g.font].library(), ft, place.origin, std::nullopt, c.bitmap, o.freetype_overlap);
        } else {
          convert_outline(ft, place, outline);
          renderer.render(outline, o.flattening, c.bitmap);
        }
        out.rasterize_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        c.left = static_cast<int>(-ox);
        c.top = static_cast<int>(-oy);
      }
      };
      try {
        draw(g.glyph);
      } catch (const Error& e) {
        if (out.failed_glyphs++ == 0) out.first_failure = e.what();
        c = Cached{};
        try {
          if (g.glyph != 0) draw(0);
        } catch (const Error&) {
          c = Cached{};
        }
      }
      it = cache.emplace(key, std::move(c)).first;
      ++out.rasterized;
    }
    const Cached& c = it->second;
    if (c.bitmap.width() == 0) continue;
    const std::int64_t x0 = ix + c.left, y0 = iy + c.top;
    if (y0 >= layout.height || y0 + c.bitmap.height() <= 0 || x0 >= layout.width || x0 + c.bitmap.width() <= 0) continue;
    const Stamp stamp{&c.bitmap, x0, y0};
    const std::int64_t first = std::max<std::int64_t>(0, y0) / kBandRows, last = std::min<std::int64_t>(layout.height - 1, y0 + c.bitmap.height() - 1) / kBandRows;
    for (std::int64_t b = first; b <= last; ++b) bands[static_cast<std::size_t>(b)].push_back(stamp);
  }
  // Each band of rows takes its glyphs in layout order, so every pixel sees the same sequence of unions as
  // it would in one pass, whatever the number of threads.
  parallel_for(bands.size(), o.jobs, [&](std::size_t b) {
    const std::int64_t band_y0 = static_cast<std::int64_t>(b) * kBandRows, band_y1 = std::min<std::int64_t>(band_y0 + kBandRows, layout.height);
    std::memset(out.coverage.row(static_cast<int>(band_y0)), 0, static_cast<std::size_t>(band_y1 - band_y0) * layout.width);
    for (const Stamp& s : bands[b]) {
      const GrayImage& bitmap = *s.bitmap;
      const int xa = static_cast<int>(std::max<std::int64_t>(0, -s.x0)), xb = static_cast<int>(std::min<std::int64_t>(bitmap.width(), layout.width - s.x0));
      const int ya = static_cast<int>(std::max(band_y0 - s.y0, std::int64_t{0})), yb = static_cast<int>(std::min<std::int64_t>(bitmap.height(), band_y1 - s.y0));
      for (int y = ya; y < yb; ++y) {
        const std::uint8_t* src = bitmap.row(y) + xa;
        std::uint8_t* dst = out.coverage.row(static_cast<int>(s.y0 + y)) + (s.x0 + xa);
        for (int x = 0; x < xb - xa; ++x) {
          const int a = dst[x], c = src[x];
          dst[x] = static_cast<std::uint8_t>(a + c - (a * c + 127) / 255);  // union of coverages
        }
      }
    }
  });

  // Colour once per coverage level: a 256-entry table of fg over bg, blended in linear light (or sRGB).
  auto& table = out.palette;
  const bool linear = o.blend == Blend::Linear;
  auto decode = [&](std::uint8_t v) { return linear ? srgb_to_linear(v / 255.0) : v / 255.0; };
  auto encode = [&](double v) { return static_cast<std::uint8_t>(std::lround(std::clamp(linear ? linear_to_srgb(v) : v, 0.0, 1.0) * 255)); };
  const double fa = o.fg.a / 255.0, ba = o.bg.a / 255.0;
  for (int cov = 0; cov < 256; ++cov) {
    const double a = fa * cov / 255.0;
    const double out_a = a + ba * (1 - a);
    auto mix = [&](std::uint8_t f, std::uint8_t b) {
      if (out_a <= 0) return std::uint8_t{0};
      return encode((decode(f) * a + decode(b) * ba * (1 - a)) / out_a);
    };
    table[cov] = out_a <= 0 ? Rgba{o.fg.r, o.fg.g, o.fg.b, 0}
                            : Rgba{mix(o.fg.r, o.bg.r), mix(o.fg.g, o.bg.g), mix(o.fg.b, o.bg.b), static_cast<std::uint8_t>(std::lround(out_a * 255))};
  }
  return out;
}

RgbaImage TextImage::to_rgba() const {
  RgbaImage rgba(coverage.width(), coverage.height());
  const auto cov = coverage.pixels();
  const auto px = rgba.pixels();
  for (std::size_t i = 0; i < cov.size(); ++i) px[i] = palette[cov[i]];
  return rgba;
}

}  // namespace glyphscan
