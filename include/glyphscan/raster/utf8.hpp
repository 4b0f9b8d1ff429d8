#pragma once
// Strict UTF-8 decoding (RFC 3629): overlong forms, surrogates, code points above U+10FFFF, stray
// continuation bytes and truncated sequences are each one invalid sequence, replaced by U+FFFD.
// Decoding never reads past the end of the input.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace glyphscan {

struct Utf8Result {
  std::u32string text;
  std::size_t invalid_count = 0;      // invalid sequences replaced by U+FFFD
  std::size_t first_invalid_offset = 0;  // byte offset of the first one (when invalid_count > 0)
};

Utf8Result decode_utf8(std::string_view bytes);
std::string encode_utf8(char32_t codepoint);
std::string encode_utf8(std::u32string_view text);
// A code point as Unicode writes it: "U+0041", "U+1F600".
std::string codepoint_label(char32_t codepoint);

// Text from a font (names, glyph names, versions) made safe for a terminal: C0 and C1 control characters
// and DEL as \xNN or \uNNNN, the bidi controls that reorder what a terminal shows (U+202A-U+202E,
// U+2066-U+2069) as \uNNNN, invalid UTF-8 as U+FFFD. An escape sequence in a font's name can otherwise
// clear the screen, recolour it or set the window title.
std::string printable(std::string_view bytes);

}  // namespace glyphscan
