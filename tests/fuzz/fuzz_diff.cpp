// Fuzz target (f): font bytes -> diff from the small test font tests/data/diff-old.ttf to them (glyph
// pairing by name or code point, code point changes, outlines, renders, the words shaped in each), and the
// JSON and the page written from each report. Pairs are at most the test font's seven glyphs, so an input
// costs what its parsers and those glyphs cost; a font against itself is tests/test_diff.cpp's (every
// hostile seed: a composite that doubles at each level takes seconds a load under ASan).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "glyphscan/font/file_io.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/text/font_diff.hpp"

using namespace glyphscan;

namespace {
FontDiffOptions options() {
  FontDiffOptions o;
  o.sizes = {9};
  o.word_size_px = 11;
  o.words = {U"AV", U"n\u0308"};
  return o;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto other_bytes =
      std::make_shared<const std::vector<std::uint8_t>>(read_file(GLYPHSCAN_SOURCE_DIR "/tests/data/diff-old.ttf", "font"));
  auto bytes = std::make_shared<const std::vector<std::uint8_t>>(data, data + size);
  try {
    Font a = Font::from_memory(bytes, "fuzz");
    const FontDiffOptions o = options();
    Font other = Font::from_memory(other_bytes, "diff-old.ttf");
    const FontDiffReport r = diff_fonts(other, a, o);  // the input as the new release
    JsonWriter j;
    font_diff_json(j, o, r);
    (void)font_diff_html(other, a, o, r, "fuzz", 4);
  } catch (const Error&) {
    // refused cleanly: the outcome bad input is to have
  }
  return 0;
}
