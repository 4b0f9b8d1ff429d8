#pragma once
// Shaping (private to the text layer: it holds HarfBuzz's types): the glyphs of a stretch of text in
// visual order. Bidi levels come from the bidi stage; each run of one level and one font is shaped by
// HarfBuzz on our FreeType face; the first font that has a character draws it.
#include <hb.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "glyphscan/font/font.hpp"
#include "glyphscan/text/layout.hpp"
#include "glyphscan/text/options.hpp"

namespace glyphscan {

struct ShapedGlyph {
  int font;
  unsigned glyph;
  double advance, x_offset, y_offset;  // pixels: the advance along the line, the offsets as HarfBuzz gives them (y up)
  std::uint32_t cluster;               // index of its first character in the text
  bool rotated = false;                // in vertical text, a glyph set sideways (UAX #50's R: Latin), shaped horizontally
};

double advance_sum(const std::vector<ShapedGlyph>& glyphs);

// A HarfBuzz font on one of our faces, with the hinting's load flags.
struct HbFont {
  hb_font_t* font = nullptr;
  HbFont(Font& f, Hinting hinting);
  ~HbFont();
  HbFont(const HbFont&) = delete;
  HbFont& operator=(const HbFont&) = delete;
};

// Sets the fonts to the options' size and checks the options (features, direction, script) at once,
// before any thread starts. One Shaper per thread: HarfBuzz fonts on a FreeType face are not shareable.
class Shaper {
 public:
  Shaper(std::vector<Font>& fonts, const TextOptions& options);

  // The glyphs of text[begin, end) in visual order. A tab advances the pen to the next tab stop from the
  // start; other control characters take no room; both draw nothing. With count_missing, the characters
  // no font has and the controls are counted in missing and controls.
  std::vector<ShapedGlyph> shape(const std::u32string& text, std::size_t begin, std::size_t end, bool count_missing);
  // The whole text in the first font, as hb-shape shapes it (shape_text in layout.hpp).
  std::vector<GlyphPosition> shape_in_first_font(const std::u32string& text);

  int missing = 0;
  int controls = 0;
  bool right_to_left = false;  // the base direction of the text shaped last

 private:
  double next_tab_stop(double x);
  int run_font(const std::u32string& text, std::size_t at);
  bool has_vertical_form(int font, char32_t c);

  std::vector<Font>& fonts_;
  std::vector<std::unique_ptr<HbFont>> hb_;
  const TextOptions& options_;
  std::vector<hb_feature_t> features_;
  double tab_px_ = -1;  // the tab stops' spacing, found at the first tab
  std::map<std::pair<int, char32_t>, bool> vertical_forms_;  // has_vertical_form's answers
};

}  // namespace glyphscan
