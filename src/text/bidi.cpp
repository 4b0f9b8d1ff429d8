#include "glyphscan/text/bidi.hpp"

#include <fribidi.h>

#include <algorithm>
#include <iterator>

namespace glyphscan {
namespace {

// Explicit formatting characters nested deeper than this are ignored, as UAX #9 ignores those past its
// max_depth of 125 (rules X5a-X5c, X6a, X7): each nesting raises the level by at most two, so the levels
// FriBiDi is given stay below 125, and its own overflow handling is never reached. FriBiDi 1.0.8
// (Debian 12) indexes its isolate stack at -1 there (fribidi#167, oss-fuzz 34695), so text could crash it.
constexpr std::size_t kMaxBidiNesting = 60;

// Ignores the initiators nested past kMaxBidiNesting and the terminators that close them: an embedding
// or override (LRE, RLE, LRO, RLO and its PDF) becomes BN, which rule X9 removes; an isolate (LRI, RLI, FSI
// and its PDI) becomes ON, the neutral an overflowing isolate initiator is treated as.
void ignore_nesting_past_limit(std::vector<FriBidiCharType>& types) {
  struct Opened {
    bool isolate, ignored;
  };
  std::vector<Opened> open;
  for (FriBidiCharType& t : types) {
    const bool isolate = t == FRIBIDI_TYPE_LRI || t == FRIBIDI_TYPE_RLI || t == FRIBIDI_TYPE_FSI;
    if (isolate || t == FRIBIDI_TYPE_LRE || t == FRIBIDI_TYPE_RLE || t == FRIBIDI_TYPE_LRO || t == FRIBIDI_TYPE_RLO) {
      const bool ignored = open.size() >= kMaxBidiNesting;
      open.push_back({isolate, ignored});
      if (ignored) t = isolate ? FRIBIDI_TYPE_ON : FRIBIDI_TYPE_BN;
    } else if (t == FRIBIDI_TYPE_PDI) {  // closes the innermost isolate and the embeddings inside it
      const auto it = std::find_if(open.rbegin(), open.rend(), [](const Opened& o) { return o.isolate; });
      if (it == open.rend()) continue;  // matches nothing: FriBiDi treats it as a neutral
      if (it->ignored) t = FRIBIDI_TYPE_ON;
      open.erase(std::next(it).base(), open.end());
    } else if (t == FRIBIDI_TYPE_PDF) {  // closes the innermost embedding, unless an isolate is innermost
      if (open.empty() || open.back().isolate) continue;
      if (open.back().ignored) t = FRIBIDI_TYPE_BN;
      open.pop_back();
    }
  }
}

}  // namespace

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
  ignore_nesting_past_limit(types);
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
