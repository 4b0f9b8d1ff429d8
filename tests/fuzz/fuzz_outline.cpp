// Fuzz target (b): raw bytes -> points, tags and contours -> FreeType outline and our own Outline, anywhere
// on or off a small canvas, with huge and non-finite coordinates -> conversion (checked against FreeType's
// own FT_Outline_Decompose, segment for segment), flattening, filling. FreeType itself is not
// instrumented: this target is where coverage of our code grows.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "glyphscan/font/font.hpp"
#include "glyphscan/font/freetype.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/raster.hpp"
#include "reference.hpp"

using namespace glyphscan;

namespace {

struct Reader {
  const std::uint8_t* p;
  std::size_t n;
  template <class T>
  T get() {
    T v{};
    const std::size_t k = std::min(sizeof(T), n);
    std::memcpy(&v, p, k);
    p += k;
    n -= k;
    return v;
  }
};

constexpr int kMaxPoints = 200;
constexpr int kMaxCanvas = 64;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader r{data, size};
  const int w = 1 + r.get<std::uint8_t>() % kMaxCanvas, h = 1 + r.get<std::uint8_t>() % kMaxCanvas;
  const int n_points = r.get<std::uint8_t>() % kMaxPoints;
  const int n_contours = n_points ? 1 + r.get<std::uint8_t>() % std::min(n_points, 16) : 0;
  const std::uint8_t mode = r.get<std::uint8_t>();
  const int shift = mode & 31;  // from tiny coordinates to beyond 26.6's usual range

  // FreeType outline: consistent arrays (FreeType trusts n_points and the contour ends).
  std::vector<FT_Vector> pts(n_points);
  std::vector<char> tags(n_points);
  std::vector<short> ends(n_contours);
  for (int i = 0; i < n_points; ++i) {
    pts[i].x = static_cast<FT_Pos>(r.get<std::int16_t>()) << shift >> 4;
    pts[i].y = static_cast<FT_Pos>(r.get<std::int16_t>()) << shift >> 4;
    tags[i] = static_cast<char>(r.get<std::uint8_t>() % 3 == 0 ? FT_CURVE_TAG_ON : r.get<std::uint8_t>() % 2 ? FT_CURVE_TAG_CONIC : FT_CURVE_TAG_CUBIC);
  }
  for (int c = 0; c < n_contours; ++c) ends[c] = static_cast<short>(c + 1 == n_contours ? n_points - 1 : (n_points - 1) * (c + 1) / n_contours);
  FT_Outline ft{};
  ft.n_points = static_cast<short>(n_points);
  ft.n_contours = static_cast<short>(n_contours);
  ft.points = pts.data();
  ft.tags = tags.data();
  ft.contours = ends.data();
  ft.flags = (mode & 32) ? FT_OUTLINE_EVEN_ODD_FILL : 0;

  Placement place{w, h, {static_cast<std::int64_t>(r.get<std::int32_t>()) >> (mode >> 6), static_cast<std::int64_t>(r.get<std::int32_t>()) >> (mode >> 6)}};
  GrayImage canvas(w, h);
  Renderer renderer;
  Outline outline;
  // Differential: our decomposition must be FreeType's, refusals included.
  if (reference::convert_like_freetype(ft, place) == reference::Agreement::Differ) std::abort();
  try {
    convert_outline(ft, place, outline);
    outline.validate();
    renderer.render(outline, Flattening{FlattenMode::Exact, 0.05}, canvas);
    renderer.render(outline, Flattening{FlattenMode::FreeType}, canvas);
  } catch (const Error&) {
  }

  // Our own Outline straight from doubles, NaN and infinity included: validate must stop them.
  Outline raw;
  auto point = [&] { return Vec2{r.get<double>(), r.get<double>()}; };
  const int segments = r.get<std::uint8_t>() % 64;
  raw.move_to(point());
  for (int i = 0; i < segments; ++i) {
    switch (r.get<std::uint8_t>() % 4) {
      case 0: raw.line_to(point()); break;
      case 1: raw.quad_to(point(), point()); break;
      case 2: raw.cubic_to(point(), point(), point()); break;
      default: raw.move_to(point());
    }
  }
  try {
    raw.validate();
    renderer.render(raw, Flattening{FlattenMode::Exact, 0.1}, canvas);
  } catch (const Error&) {
  }
  return 0;
}
