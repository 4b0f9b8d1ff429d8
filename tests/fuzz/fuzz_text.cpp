// Fuzz target (c): bytes -> UTF-8 text -> shaping, bidi, wrapping, layout (horizontal or vertical), rendering.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/utf8.hpp"
#include "glyphscan/text.hpp"

using namespace glyphscan;

namespace {
constexpr std::size_t kMaxFuzzTextBytes = 2048;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  static std::vector<Font> fonts = [] {
    std::vector<Font> f;
    f.push_back(Font::open_default());
    return f;
  }();
  TextOptions o;
  o.size_px = 4 + data[0] % 40;
  if (data[0] & 0x80) o.direction = "ttb";  // vertical: columns, sideways Latin, wrapped by a height
  if (data[1] & 1) (o.direction.empty() ? o.width : o.height) = 20 + data[1] * 2;
  o.align = static_cast<Align>(data[1] % 3);
  o.subpixel = 1 + (data[1] >> 4);
  const Utf8Result decoded = decode_utf8(std::string_view(reinterpret_cast<const char*>(data + 2), std::min(size - 2, kMaxFuzzTextBytes)));
  std::u32string text = decoded.text;
  if ((data[1] & 0x1E) == 0x1E && !text.empty()) {  // one input in sixteen: long enough for the parallel paths
    o.jobs = 2;
    while (text.size() <= kParallelTextChars) text += decoded.text + U'\n';
  }
  try {
    const TextLayout layout = layout_text(fonts, text, o);
    (void)render_text(fonts, layout, o);
  } catch (const Error&) {
  }
  return 0;
}
