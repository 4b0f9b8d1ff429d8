// builtin_words: a few words per script for diff's shaped renders, chosen for what changes between font
// versions: kerning pairs (AV, To, Wa, LT), ligatures (fi, ffl), stacked and combining marks, joining forms
// and conjuncts.
#include <algorithm>

#include "glyphscan/text/font_diff.hpp"

namespace glyphscan {
namespace {

struct ScriptWords {
  const char* script;  // ISO 15924
  std::initializer_list<const char32_t*> words;
};

const ScriptWords kWords[] = {
    {"Latn", {U"Hamburgefonstiv", U"AVATAR", U"Type", U"WAVE", U"Yacht", U"LTAV", U"To Vo Wa", U"office", U"fjord", U"baffle",
              U"na\u00efve", U"\u00c5ngstr\u00f6m", U"r\u00e9sum\u00e9", U"Stra\u00dfe", U"\u0141\u00f3d\u017a", U"Vi\u1ec7t",
              U"n\u0308 a\u0301\u0323", U"0123456789", U"(H) [n] {o}", U"\u201cHi!\u201d"}},
    {"Cyrl", {U"\u0421\u044a\u0435\u0448\u044c", U"\u0416\u0423\u0420\u041d\u0410\u041b", U"\u0451\u043b\u043a\u0430",
              U"\u0414\u043e\u0431\u0440\u044b\u0439", U"\u0413\u0443\u0433\u043b"}},
    {"Grek", {U"\u0391\u03bb\u03c6\u03ac\u03b2\u03b7\u03c4\u03bf", U"\u03a4\u03a5\u03a0\u039f\u03a3", U"\u03b3\u03c1\u03ac\u03bc\u03bc\u03b1",
              U"\u03a8\u03c5\u03c7\u03ae"}},
    {"Armn", {U"\u0540\u0561\u0575\u0565\u0580\u0565\u0576"}},
    {"Geor", {U"\u10e5\u10d0\u10e0\u10d7\u10e3\u10da\u10d8"}},
    {"Hebr", {U"\u05e9\u05c1\u05b8\u05dc\u05d5\u05b9\u05dd", U"\u05e2\u05d1\u05e8\u05d9\u05ea"}},
    {"Arab", {U"\u0627\u0644\u0639\u0631\u0628\u064a\u0629", U"\u0645\u0631\u062d\u0628\u0627", U"\u0643\u062a\u0627\u0628",
              U"\u0628\u0650\u0633\u0652\u0645\u0650"}},
    {"Deva", {U"\u0939\u093f\u0928\u094d\u0926\u0940", U"\u0928\u092e\u0938\u094d\u0924\u0947", U"\u0915\u094d\u0937\u0924\u094d\u0930\u093f\u092f"}},
    {"Beng", {U"\u09ac\u09be\u0982\u09b2\u09be"}},
    {"Thai", {U"\u0e20\u0e32\u0e29\u0e32\u0e44\u0e17\u0e22", U"\u0e2a\u0e27\u0e31\u0e2a\u0e14\u0e35"}},
    {"Hani", {U"\u6f22\u5b57", U"\u4e2d\u6587\u5b57\u4f53"}},
    {"Kana", {U"\u3072\u3089\u304c\u306a", U"\u30ab\u30bf\u30ab\u30ca"}},
    {"Hang", {U"\ud55c\uad6d\uc5b4"}},
};

bool maps_all(const Font& font, const std::u32string& word) {
  return std::all_of(word.begin(), word.end(), [&](char32_t c) { return c == U' ' || font.glyph_index(c) != 0; });
}

}  // namespace

std::vector<ScriptWord> builtin_words(const Font& old_font, const Font& new_font) {
  std::vector<ScriptWord> out;
  for (const ScriptWords& list : kWords)
    for (const char32_t* w : list.words)
      if (maps_all(old_font, w) || maps_all(new_font, w)) out.push_back({list.script, w});
  return out;
}

}  // namespace glyphscan
