#pragma once
// Breaking: where lines must end (UAX #14's mandatory breaks), where they may (its break opportunities,
// from ICU), grapheme clusters, and the Stream-Safe Text Format that keeps shaping time bounded.
#include <string>
#include <vector>

namespace glyphscan {

// Lines end, as Unicode says (UAX #14's mandatory breaks), at LF, CR LF, CR, VT, FF, NEL, U+2028 and
// U+2029: the length of the line end at text[i], 0 for none. Tabs advance to tab stops; other control
// characters are not drawn (TextLayout::controls counts them).
std::size_t line_end_length(const std::u32string& text, std::size_t i);

// UAX #15's Stream-Safe Text Format: a U+034F COMBINING GRAPHEME JOINER after every kMaxNonStarters
// characters of non-zero combining class in a row (it is default-ignorable: nothing is drawn for it).
// HarfBuzz still shapes a base and all its marks as one cluster, in time quadratic in the marks (100,000
// took over a minute; a megabyte of text in runs of 256 takes about a second), so more than
// kMaxMarksInRow combining marks in a row are refused with an Error
// that names the place.
inline constexpr int kMaxNonStarters = 30;
inline constexpr int kMaxMarksInRow = 256;
std::u32string stream_safe(const std::u32string& text);

// Break opportunities of one paragraph (no line ends inside), by ICU's UAX #14 of Unicode 15 (ICU 72):
// allowed[i] says whether a line may end after paragraph[i] (never after the last). Emoji ZWJ sequences,
// flags, keycaps, modifiers and variation selectors stay whole. `language` (BCP 47) tailors the rules.
std::vector<bool> line_break_opportunities(const std::u32string& paragraph, const std::string& language);

// Where each grapheme cluster (UAX #29, extended) begins: a line cut inside a word longer than the width
// falls on one of them, so that no flag, emoji sequence or base with its marks is cut in two.
std::vector<bool> grapheme_starts(const std::u32string& paragraph);

}  // namespace glyphscan
