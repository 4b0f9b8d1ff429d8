#pragma once
// The names of glyphscan's option values, as the command line, the Python module and the JSON reports spell
// them: each enumeration's names in one table beside the enumeration (kFillRuleNames in outline.hpp, and so
// on), read by parse_name and written by name_of, so that the three never disagree; and numbers as text.
#include <cstddef>
#include <string>
#include <string_view>

#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/utf8.hpp"

namespace glyphscan {

// The shortest text that reads back as exactly `v` (std::to_chars, in %g's choice of fixed or exponent, so
// 0.0002 rather than 2e-04), with -0 written as 0: for messages, JSON and the listings, so that 431590.5
// stays 431590.5 and 7.265625 is not cut to 7.26562.
std::string exact_number(double v);

template <class E>
struct Named {
  E value;
  const char* name;
};

// "none, light, normal": a table's names, for messages and --help.
template <class E, std::size_t N>
std::string names_of(const Named<E> (&names)[N]) {
  std::string list;
  for (const Named<E>& n : names) list += (list.empty() ? "" : ", ") + std::string(n.name);
  return list;
}

// The value a name stands for; throws Error "WHAT: 'text' is not one of a, b, c" for any other.
template <class E, std::size_t N>
E parse_name(const Named<E> (&names)[N], std::string_view text, std::string_view what) {
  for (const Named<E>& n : names)
    if (text == n.name) return n.value;
  throw Error(std::string(what) + ": '" + printable(std::string(text)) + "' is not one of " + names_of(names));
}

template <class E, std::size_t N>
const char* name_of(const Named<E> (&names)[N], E value) {
  for (const Named<E>& n : names)
    if (n.value == value) return n.name;
  return "?";
}

}  // namespace glyphscan
