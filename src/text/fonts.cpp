#include "glyphscan/text/fonts.hpp"

#include <fontconfig/fontconfig.h>
#include <sys/stat.h>
#include <unicode/uchar.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <memory>
#include <set>

#include "glyphscan/font/paint.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/utf8.hpp"
#include "glyphscan/text/breaking.hpp"

namespace glyphscan {

namespace {

struct FcConfigDeleter {
  void operator()(FcConfig* c) const { FcConfigDestroy(c); }
};
using Config = std::unique_ptr<FcConfig, FcConfigDeleter>;

Config load_config() {
  Config config(FcInitLoadConfigAndFonts());
  if (!config) throw Error("fontconfig is not available");
  return config;
}

// The best match of a pattern: its file and face, empty when there is none.
struct Match {
  std::string path, family;
  int index = 0;
  FcCharSet* charset = nullptr;  // owned by the pattern, valid while it lives
};
template <class F>
void with_match(FcConfig* config, FcPattern* pattern, F use) {
  FcConfigSubstitute(config, pattern, FcMatchPattern);
  FcDefaultSubstitute(pattern);
  FcResult result = FcResultNoMatch;
  FcPattern* found = FcFontMatch(config, pattern, &result);
  Match m;
  if (found) {
    FcChar8* file = nullptr;
    FcChar8* family = nullptr;
    if (FcPatternGetString(found, FC_FILE, 0, &file) == FcResultMatch) m.path = reinterpret_cast<const char*>(file);
    if (FcPatternGetString(found, FC_FAMILY, 0, &family) == FcResultMatch) m.family = reinterpret_cast<const char*>(family);
    FcPatternGetInteger(found, FC_INDEX, 0, &m.index);
    FcPatternGetCharSet(found, FC_CHARSET, 0, &m.charset);
  }
  use(m);
  if (found) FcPatternDestroy(found);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::pair<std::string, int> parse_font_spec(const std::string& spec) {
  struct stat st {};
  const std::size_t colon = spec.rfind(':');
  if (::stat(spec.c_str(), &st) == 0 || colon == std::string::npos || colon + 1 == spec.size()) return {spec, 0};
  const std::string index = spec.substr(colon + 1);
  if (!std::all_of(index.begin(), index.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) return {spec, 0};
  if (index.size() > 5 || std::stoi(index) > 65535) throw Error("font '" + spec + "': the face index " + index + " is out of range");
  return {spec.substr(0, colon), std::stoi(index)};
}

std::pair<std::string, int> find_font_family(const std::string& family) {
  if (family.empty()) throw Error("--font-family: the family name is empty");
  const Config config = load_config();
  FcPattern* pattern = FcNameParse(reinterpret_cast<const FcChar8*>(family.c_str()));
  if (!pattern) throw Error("--font-family: '" + family + "' is not a fontconfig pattern (like \"DejaVu Sans:bold\")");
  std::pair<std::string, int> out;
  std::string substitute;
  with_match(config.get(), pattern, [&](const Match& m) {
    out = {m.path, m.index};
    substitute = m.family;
  });
  FcPatternDestroy(pattern);
  if (out.first.empty()) throw Error("--font-family: no font found for '" + family + "'");
  // A generic family names no family of its own: whatever fontconfig picks for it is right.
  static const std::set<std::string> kGeneric = {"sans-serif", "sans", "serif", "monospace", "mono", "cursive",
                                                  "fantasy", "system-ui", "emoji", "math"};
  const std::string wanted = lower(family.substr(0, family.find(':')));
  if (!kGeneric.count(wanted) && lower(substitute).find(wanted) == std::string::npos) {
    // Pango and CSS put the style in the name ("DejaVu Sans Bold"); fontconfig after a colon.
    static const std::set<std::string> kStyles = {"bold",      "italic", "oblique", "light", "medium", "black", "thin",
                                                  "semibold",  "heavy",  "regular", "book",  "condensed", "extralight",
                                                  "extrabold", "semi-bold", "ultralight", "demibold"};
    std::string hint;
    if (const std::size_t space = family.rfind(' '); family.find(':') == std::string::npos && space != std::string::npos &&
                                                    kStyles.count(lower(family.substr(space + 1))))
      hint = "; a style goes after a colon here: \"" + family.substr(0, space) + ":" + lower(family.substr(space + 1)) + "\"";
    throw Error("--font-family: no font of family '" + family + "' (fontconfig would substitute '" + substitute + "')" + hint);
  }
  return out;
}

bool needs_no_glyph(char32_t c) {
  return c < 0x20 || (c >= 0x7F && c <= 0x9F) || c == 0x2028 || c == 0x2029 ||
         u_hasBinaryProperty(static_cast<UChar32>(c), UCHAR_DEFAULT_IGNORABLE_CODE_POINT);
}

std::vector<bool> emoji_presentation(const std::u32string& text) { return emoji_presentation(text, grapheme_starts(text)); }

std::vector<bool> emoji_presentation(const std::u32string& text, const std::vector<bool>& starts) {
  std::vector<bool> out(text.size(), false);
  for (std::size_t begin = 0; begin < text.size();) {
    std::size_t end = begin + 1;
    while (end < text.size() && !starts[end]) ++end;
    bool emoji = u_hasBinaryProperty(static_cast<UChar32>(text[begin]), UCHAR_EMOJI_PRESENTATION);
    for (std::size_t i = begin + 1; i < end; ++i) {
      const char32_t c = text[i];
      if (c == 0xFE0E) emoji = false;  // VS15: text presentation asked for
      if (c == 0xFE0F || c == 0x20E3 || (c >= 0xE0020 && c <= 0xE007F) || u_hasBinaryProperty(static_cast<UChar32>(c), UCHAR_EMOJI_MODIFIER) ||
          (c == 0x200D && i + 1 < end && u_hasBinaryProperty(static_cast<UChar32>(text[i + 1]), UCHAR_EXTENDED_PICTOGRAPHIC)))
        emoji = true;
    }
    for (std::size_t i = begin; i < end; ++i) out[i] = emoji;
    begin = end;
  }
  return out;
}

bool continues_cluster(char32_t c) {
  const auto u = static_cast<UChar32>(c);
  const auto type = static_cast<UCharCategory>(u_charType(u));
  return needs_no_glyph(c) || type == U_NON_SPACING_MARK || type == U_ENCLOSING_MARK || type == U_COMBINING_SPACING_MARK ||
         u_hasBinaryProperty(u, UCHAR_EMOJI_MODIFIER);
}

std::vector<char32_t> characters_without_font(std::vector<Font>& fonts, const std::u32string& text, bool color) {
  std::vector<char32_t> out;
  std::set<char32_t> seen;
  const std::vector<bool> emoji = color ? emoji_presentation(text) : std::vector<bool>();
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char32_t c = text[i];
    if (needs_no_glyph(c) || (color && !emoji[i]) || !seen.insert(c).second) continue;
    const bool found = std::any_of(fonts.begin(), fonts.end(), [&](Font& f) {
      const unsigned g = f.glyph_index(c);
      return g != 0 && (!color || has_color_glyph(f, g));
    });
    if (!found) out.push_back(c);
  }
  return out;
}

Fallback fallback_fonts(const std::vector<char32_t>& characters, bool color) {
  Fallback out;
  if (characters.empty()) return out;
  const Config config = load_config();
  std::set<std::pair<std::string, int>> chosen;
  for (char32_t c : characters) {
    FcPattern* pattern = FcPatternCreate();
    FcCharSet* wanted = FcCharSetCreate();
    FcCharSetAddChar(wanted, c);
    FcPatternAddCharSet(pattern, FC_CHARSET, wanted);
    if (color)
      FcPatternAddBool(pattern, FC_COLOR, FcTrue);
    else
      FcPatternAddBool(pattern, FC_SCALABLE, FcTrue);  // an outline to draw, not a bitmap strike
    bool covered = false;
    with_match(config.get(), pattern, [&](const Match& m) {
      // Fontconfig returns its best font even when none has the character: its charset says.
      if (m.path.empty() || !m.charset || !FcCharSetHasChar(m.charset, c)) return;
      covered = true;
      if (chosen.size() < kMaxFallbackFonts && chosen.insert({m.path, m.index}).second) out.fonts.emplace_back(m.path, m.index);
    });
    FcCharSetDestroy(wanted);
    FcPatternDestroy(pattern);
    if (!covered) out.uncovered.push_back(c);
  }
  return out;
}

std::string describe_characters(const std::vector<char32_t>& characters) {
  constexpr std::size_t kListed = 8;
  std::string out;
  for (std::size_t i = 0; i < std::min(kListed, characters.size()); ++i) {
    char code[16];
    std::snprintf(code, sizeof code, "U+%04X", static_cast<unsigned>(characters[i]));
    out += (i ? ", " : "") + std::string(code);
    if (!needs_no_glyph(characters[i])) out += " '" + encode_utf8(characters[i]) + "'";
  }
  if (characters.size() > kListed) out += " and " + std::to_string(characters.size() - kListed) + " more";
  return out;
}

std::vector<char32_t> add_fallback_fonts(std::vector<Font>& fonts, const std::u32string& text) {
  for (const bool color : {true, false}) {
    const std::vector<char32_t> wanted = characters_without_font(fonts, text, color);
    if (wanted.empty()) continue;
    for (const auto& [path, index] : fallback_fonts(wanted, color).fonts) {
      if (fonts.size() >= kMaxFonts) break;
      try {
        fonts.push_back(Font::open(path, index, FontNeeds::OutlinesOrColor));
      } catch (const Error&) {  // a font fontconfig lists that FreeType cannot use is passed over
      }
    }
  }
  return characters_without_font(fonts, text);
}

}  // namespace glyphscan
