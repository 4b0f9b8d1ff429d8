#include "glyphscan/raster/utf8.hpp"

#include <cstdio>

namespace glyphscan {

Utf8Result decode_utf8(std::string_view s) {
  Utf8Result r;
  r.text.reserve(s.size());
  std::size_t i = 0;
  const std::size_t n = s.size();
  auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  auto invalid = [&](std::size_t at) {
    if (r.invalid_count++ == 0) r.first_invalid_offset = at;
    r.text.push_back(U'\uFFFD');
  };
  while (i < n) {
    const unsigned char b0 = byte(i);
    if (b0 < 0x80) {
      r.text.push_back(b0);
      ++i;
      continue;
    }
    int len = 0;
    char32_t cp = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte (Unicode table 3-7)
    if (b0 >= 0xC2 && b0 <= 0xDF) {
      len = 2;
      cp = b0 & 0x1F;
    } else if (b0 >= 0xE0 && b0 <= 0xEF) {
      len = 3;
      cp = b0 & 0x0F;
      if (b0 == 0xE0) lo = 0xA0;  // no overlongs
      if (b0 == 0xED) hi = 0x9F;  // no surrogates
    } else if (b0 >= 0xF0 && b0 <= 0xF4) {
      len = 4;
      cp = b0 & 0x07;
      if (b0 == 0xF0) lo = 0x90;  // no overlongs
      if (b0 == 0xF4) hi = 0x8F;  // nothing above U+10FFFF
    } else {
      invalid(i);
      ++i;
      continue;
    }
    // Consume the longest valid prefix; a broken sequence is one replacement (the "maximal subpart").
    std::size_t k = 1;
    bool ok = true;
    for (; k < static_cast<std::size_t>(len); ++k) {
      if (i + k >= n) {
        ok = false;
        break;
      }
      const unsigned char b = byte(i + k);
      const unsigned char min = k == 1 ? lo : 0x80, max = k == 1 ? hi : 0xBF;
      if (b < min || b > max) {
        ok = false;
        break;
      }
      cp = (cp << 6) | (b & 0x3F);
    }
    if (!ok) {
      invalid(i);
      i += k;
      continue;
    }
    r.text.push_back(cp);
    i += len;
  }
  return r;
}

std::string encode_utf8(char32_t c) {
  std::string out;
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
  return out;
}

std::string encode_utf8(std::u32string_view text) {
  std::string out;
  for (const char32_t c : text) out += encode_utf8(c);
  return out;
}

std::string codepoint_label(char32_t codepoint) {
  char s[16];
  std::snprintf(s, sizeof s, "U+%04X", static_cast<unsigned>(codepoint));
  return s;
}

std::string printable(std::string_view bytes) {
  std::string out;
  out.reserve(bytes.size());
  for (const char32_t c : decode_utf8(bytes).text) {
    const bool control = c < 0x20 || (c >= 0x7f && c < 0xa0);
    const bool bidi = (c >= 0x202a && c <= 0x202e) || (c >= 0x2066 && c <= 0x2069);
    if (control || bidi) {
      char b[12];
      std::snprintf(b, sizeof b, c < 0x80 ? "\\x%02x" : "\\u%04x", static_cast<unsigned>(c));
      out += b;
    } else if (c < 0x80) {
      out += static_cast<char>(c);
    } else {
      out += encode_utf8(c);
    }
  }
  return out;
}

}  // namespace glyphscan
