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

}  // namespace glyphscan
