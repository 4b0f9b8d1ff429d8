#pragma once
// Bidi: UAX #9 through FriBiDi. Each paragraph's embedding levels and base direction, and a line's runs of
// one level put in visual order (rule L2).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace glyphscan {

struct BidiLevels {
  std::vector<std::uint8_t> levels;  // one per character; odd: right to left
  bool right_to_left = false;        // the paragraph's base direction
};
// `direction` "ltr" or "rtl" sets the base direction; anything else finds it from the text (rules P2, P3).
BidiLevels bidi_levels(std::u32string_view paragraph, const std::string& direction);

struct BidiRun {
  std::size_t begin, end;  // characters [begin, end)
  std::uint8_t level;
};
// Rule L2: from the highest level down to the lowest odd one, every maximal sequence of runs at or above
// it is reversed.
void reorder_runs(std::vector<BidiRun>& runs);

}  // namespace glyphscan
