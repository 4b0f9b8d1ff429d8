#pragma once
// The names of glyphscan's option values, as the command line, the Python module and the JSON reports spell
// them: each enumeration's names in one table beside it, read by parse_name and written by name_of, so that
// the three never disagree.
#include <cstddef>
#include <string>
#include <string_view>

#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/flatten.hpp"
#include "glyphscan/font/font.hpp"
#include "glyphscan/font/freetype_raster.hpp"
#include "glyphscan/raster/outline.hpp"
#include "glyphscan/raster/utf8.hpp"

namespace glyphscan {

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

inline constexpr Named<Hinting> kHintingNames[] = {{Hinting::None, "none"}, {Hinting::Light, "light"}, {Hinting::Normal, "normal"}};
inline constexpr Named<FillRule> kFillRuleNames[] = {{FillRule::NonZero, "nonzero"}, {FillRule::EvenOdd, "evenodd"}};
inline constexpr Named<FlattenMode> kFlattenModeNames[] = {
    {FlattenMode::Exact, "exact"}, {FlattenMode::Chords, "chords"}, {FlattenMode::FreeType, "freetype"}};
inline constexpr Named<FreeTypeOverlap> kFreeTypeOverlapNames[] = {
    {FreeTypeOverlap::Auto, "auto"}, {FreeTypeOverlap::Off, "off"}, {FreeTypeOverlap::Force, "force"}};

}  // namespace glyphscan
