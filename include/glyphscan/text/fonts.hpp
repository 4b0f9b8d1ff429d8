#pragma once
// Font selection: families as users name them, through fontconfig.
#include <string>
#include <utility>

namespace glyphscan {

// The font file fontconfig picks for a family name, with its face index.
std::pair<std::string, int> find_font_family(const std::string& family);

}  // namespace glyphscan
