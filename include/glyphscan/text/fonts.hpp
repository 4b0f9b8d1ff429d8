#pragma once
// Font selection: fonts as users name them (a file with a face, a family through fontconfig, generic
// families and styles), and fallback to the system's fonts for characters no given font has.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "glyphscan/font/font.hpp"

namespace glyphscan {

inline constexpr std::size_t kMaxFonts = 255;  // a text's fonts, given and fallback

// "PATH" or "PATH:INDEX" (a face of a collection). A path that exists as given is taken whole, so that a
// file name with a colon still opens; otherwise a trailing ":N" is the face index.
std::pair<std::string, int> parse_font_spec(const std::string& spec);

// The font file fontconfig picks for a family name with its face index. Fontconfig's syntax: a family,
// a generic family (sans-serif, serif, monospace, ...), with styles after a colon ("DejaVu Sans:bold").
// A named family that fontconfig would replace by another is refused, naming the substitute.
std::pair<std::string, int> find_font_family(const std::string& family);

// Characters that draw nothing and need no font: controls, line ends and default-ignorable code points
// (joiners, variation selectors, tags, bidi controls: Unicode's Default_Ignorable_Code_Point).
bool needs_no_glyph(char32_t c);

// Which characters of `text` are drawn as emoji, in colour where a font has them so, by whole emoji
// sequence (UTS #51): a grapheme cluster (UAX #29, which keeps an emoji sequence whole) is an emoji when its
// first character has Emoji_Presentation (😀, the regional indicators of flags) and no VS15 (U+FE0E) asks
// for text, or when it holds a VS16 (U+FE0F), a keycap (U+20E3: 1⃣), a skin-tone modifier (✌🏿), a ZWJ
// joining pictographs (❤‍🔥 without its VS16), or emoji tags (the flags of England, Scotland, Wales).
std::vector<bool> emoji_presentation(const std::u32string& text);
// The same with the text's grapheme cluster starts (grapheme_starts) already found.
std::vector<bool> emoji_presentation(const std::u32string& text, const std::vector<bool>& grapheme_starts);
// Whether text[i] belongs with the character before it in one font (marks, joiners, variation selectors,
// tags, skin-tone modifiers), so that a cluster or an emoji sequence is shaped by one font.
bool continues_cluster(char32_t c);

// The distinct characters of `text` that none of `fonts` has, in order of first appearance; with
// `color`, those of emoji presentation that no font has in colour.
std::vector<char32_t> characters_without_font(std::vector<Font>& fonts, const std::u32string& text, bool color = false);

// Fonts fontconfig has for the characters (each file and face once, at most kMaxFallbackFonts; with
// `color`, colour fonts only), and the characters no installed font has.
inline constexpr std::size_t kMaxFallbackFonts = 32;
struct Fallback {
  std::vector<std::pair<std::string, int>> fonts;
  std::vector<char32_t> uncovered;
};
Fallback fallback_fonts(const std::vector<char32_t>& characters, bool color = false);

// Completes a text's chain of fonts: for the characters no font of `fonts` has, the system's fonts that
// have them join it (fontconfig's choice, up to kMaxFonts), colour fonts first for the emoji that want
// colour, as pango does. Returns the characters still without a font.
std::vector<char32_t> add_fallback_fonts(std::vector<Font>& fonts, const std::u32string& text);

// "U+1F600 '😀', U+0378" and so on: the first few characters, for a warning; "and N more" past them.
std::string describe_characters(const std::vector<char32_t>& characters);

}  // namespace glyphscan
