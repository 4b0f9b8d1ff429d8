#include "glyphscan/text/bidi.hpp"

#include <fribidi.h>

#include <algorithm>

namespace glyphscan {

BidiLevels bidi_levels(std::u32string_view paragraph, const std::string& direction) {
  const std::size_t n = paragraph.size();
  BidiLevels out;
  out.levels.assign(n, 0);
  out.right_to_left = direction == "rtl";
  if (n == 0) return out;
  std::vector<FriBidiCharType> types(n);
  std::vector<FriBidiBracketType> brackets(n);
  std::vector<FriBidiLevel> levels(n);
  const FriBidiChar* chars = reinterpret_cast<const FriBidiChar*>(paragraph.data());
  fribidi_get_bidi_types(chars, static_cast<FriBidiStrIndex>(n), types.data());
  fribidi_get_bracket_types(chars, static_cast<FriBidiStrIndex>(n), types.data(), brackets.data());
  FriBidiParType base = direction == "rtl" ? FRIBIDI_PAR_RTL : direction == "ltr" ? FRIBIDI_PAR_LTR : FRIBIDI_PAR_ON;
  if (!fribidi_get_par_embedding_levels_ex(types.data(), brackets.data(), static_cast<FriBidiStrIndex>(n), &base, levels.data()))
    std::fill(levels.begin(), levels.end(), 0);
  out.right_to_left = base == FRIBIDI_PAR_RTL;
  for (std::size_t i = 0; i < n; ++i) out.levels[i] = static_cast<std::uint8_t>(levels[i]);
  return out;
}

void reorder_runs(std::vector<BidiRun>& runs) {
  int hi = 0, lo_odd = 255;
  for (const BidiRun& r : runs) {
    hi = std::max<int>(hi, r.level);
    if (r.level % 2) lo_odd = std::min<int>(lo_odd, r.level);
  }
  for (int level = hi; level >= lo_odd && level > 0; --level)
    for (std::size_t i = 0; i < runs.size();) {
      if (runs[i].level < level) {
        ++i;
        continue;
      }
      std::size_t j = i;
      while (j < runs.size() && runs[j].level >= level) ++j;
      std::reverse(runs.begin() + static_cast<long>(i), runs.begin() + static_cast<long>(j));
      i = j;
    }
}

}  // namespace glyphscan
