#include "glyphscan/text/breaking.hpp"

#include <hb.h>
#include <unicode/ubrk.h>
#include <unicode/utypes.h>

#include <cstdint>

#include "glyphscan/raster/error.hpp"

namespace glyphscan {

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

namespace {

// The paragraph in UTF-16 for ICU, and where each character starts in it.
struct Utf16 {
  std::vector<UChar> units;
  std::vector<std::int32_t> start;  // start[i]: the first unit of character i; start[n] = units.size()
  explicit Utf16(const std::u32string& text) {
    units.reserve(text.size());
    for (char32_t c : text) {
      start.push_back(static_cast<std::int32_t>(units.size()));
      if (c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) c = 0xFFFD;  // not a scalar value (decode_utf8 gives none)
      if (c >= 0x10000) {
        units.push_back(static_cast<UChar>(0xD800 + ((c - 0x10000) >> 10)));
        units.push_back(static_cast<UChar>(0xDC00 + ((c - 0x10000) & 0x3FF)));
      } else {
        units.push_back(static_cast<UChar>(c));
      }
    }
    start.push_back(static_cast<std::int32_t>(units.size()));
  }
};

// The boundaries of ICU's break iterator of `type` over the text: boundary[i] says whether one lies
// before character i (0 < i < n).
std::vector<bool> icu_boundaries(UBreakIteratorType type, const std::u32string& text, const std::string& language) {
  std::vector<bool> boundary(text.size() + 1, false);
  if (text.empty()) return boundary;
  const Utf16 u(text);
  UErrorCode status = U_ZERO_ERROR;
  UBreakIterator* it = ubrk_open(type, language.empty() ? "" : language.c_str(), u.units.data(), static_cast<std::int32_t>(u.units.size()), &status);
  if (U_FAILURE(status)) throw Error(std::string("ICU cannot break the text: ") + u_errorName(status));
  std::size_t i = 0;  // characters are visited in order with the boundaries
  for (std::int32_t b = ubrk_first(it); b != UBRK_DONE; b = ubrk_next(it)) {
    while (i < text.size() && u.start[i] < b) ++i;
    if (u.start[i] == b) boundary[i] = true;
  }
  ubrk_close(it);
  return boundary;
}

}  // namespace

std::vector<bool> line_break_opportunities(const std::u32string& text, const std::string& language) {
  const std::vector<bool> boundary = icu_boundaries(UBRK_LINE, text, language);
  std::vector<bool> allowed(text.size(), false);
  for (std::size_t i = 0; i + 1 < text.size(); ++i) allowed[i] = boundary[i + 1];
  return allowed;
}

std::vector<bool> grapheme_starts(const std::u32string& text) {
  std::vector<bool> boundary = icu_boundaries(UBRK_CHARACTER, text, "");
  boundary.resize(text.size());
  if (!text.empty()) boundary[0] = true;
  return boundary;
}

}  // namespace glyphscan
