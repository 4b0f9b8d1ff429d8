#include "glyphscan/text/fonts.hpp"

#include <fontconfig/fontconfig.h>

#include <cctype>

#include "glyphscan/error.hpp"

namespace glyphscan {

std::pair<std::string, int> find_font_family(const std::string& family) {
  FcConfig* config = FcInitLoadConfigAndFonts();
  if (!config) throw Error("--font-family: fontconfig is not available");
  FcPattern* pattern = FcNameParse(reinterpret_cast<const FcChar8*>(family.c_str()));
  FcConfigSubstitute(config, pattern, FcMatchPattern);
  FcDefaultSubstitute(pattern);
  FcResult result = FcResultNoMatch;
  FcPattern* match = FcFontMatch(config, pattern, &result);
  std::string path, matched_family;
  int index = 0;
  if (match) {
    FcChar8* file = nullptr;
    FcChar8* fam = nullptr;
    if (FcPatternGetString(match, FC_FILE, 0, &file) == FcResultMatch) path = reinterpret_cast<const char*>(file);
    if (FcPatternGetString(match, FC_FAMILY, 0, &fam) == FcResultMatch) matched_family = reinterpret_cast<const char*>(fam);
    FcPatternGetInteger(match, FC_INDEX, 0, &index);
    FcPatternDestroy(match);
  }
  FcPatternDestroy(pattern);
  FcConfigDestroy(config);
  if (path.empty()) throw Error("--font-family: no font found for '" + family + "'");
  auto lower = [](std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  const std::string wanted = lower(family.substr(0, family.find(':')));
  if (lower(matched_family).find(wanted) == std::string::npos)
    throw Error("--font-family: no font of family '" + family + "' (fontconfig would substitute '" + matched_family + "')");
  return {path, index};
}

}  // namespace glyphscan
