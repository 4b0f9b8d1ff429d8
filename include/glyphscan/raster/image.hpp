#pragma once
// Images in memory: GrayImage holds 8-bit coverage (0 = no ink, 255 = full), RgbaImage 8-bit sRGB with
// straight alpha. Pixel (x, y) covers the square [x, x+1) x [y, y+1), y down. Constructors refuse a canvas
// above kMaxCanvasPixels so that no value from a user or a font can make us allocate without limit.
#include <cstddef>
#include <cstdint>
#include <span>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "glyphscan/raster/uninitialized.hpp"

namespace glyphscan {

inline constexpr std::int64_t kMaxCanvasPixels = std::int64_t{1} << 28;  // 268 M pixels, 256 MiB of gray
// libpng's default limit on a PNG's width and height (png_set_user_limits): a wider or taller canvas
// could never be written, so it is refused when it is made, not after the work.
inline constexpr std::int64_t kMaxCanvasSide = 1000000;

// Throws Error naming the size and the budget when width x height is not a sane canvas.
void check_canvas_size(std::int64_t width, std::int64_t height);

class GrayImage {
 public:
  GrayImage() = default;
  GrayImage(int width, int height, std::uint8_t fill = 0);

  int width() const { return width_; }
  int height() const { return height_; }
  std::uint8_t& at(int x, int y) { return pixels_[static_cast<std::size_t>(y) * width_ + x]; }
  std::uint8_t at(int x, int y) const { return pixels_[static_cast<std::size_t>(y) * width_ + x]; }
  std::uint8_t* row(int y) { return pixels_.data() + static_cast<std::size_t>(y) * width_; }
  const std::uint8_t* row(int y) const { return pixels_.data() + static_cast<std::size_t>(y) * width_; }
  std::span<std::uint8_t> pixels() { return {pixels_.data(), pixel_count()}; }
  std::span<const std::uint8_t> pixels() const { return {pixels_.data(), pixel_count()}; }
  void fill(std::uint8_t v);
  // Becomes a cleared width x height image, reusing the storage it has (no allocation when it fits).
  void reset(int width, int height);
  // Becomes a width x height image whose pixels are unspecified, for a writer of every pixel (Renderer):
  // reset without the clearing.
  void resize(int width, int height);

 private:
  std::size_t pixel_count() const { return static_cast<std::size_t>(width_) * height_; }

  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t, UninitializedAllocator<std::uint8_t>> pixels_;  // at least width_ x height_; only grows
};

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 0;
  friend constexpr bool operator==(Rgba, Rgba) = default;
};

class RgbaImage {
 public:
  RgbaImage() = default;
  RgbaImage(int width, int height, Rgba fill = {});

  int width() const { return width_; }
  int height() const { return height_; }
  Rgba& at(int x, int y) { return pixels_[static_cast<std::size_t>(y) * width_ + x]; }
  Rgba at(int x, int y) const { return pixels_[static_cast<std::size_t>(y) * width_ + x]; }
  std::span<Rgba> pixels() { return pixels_; }
  std::span<const Rgba> pixels() const { return pixels_; }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<Rgba> pixels_;
};

// Nearest-neighbour enlargement by an integer factor (for looking at small glyphs).
GrayImage scale_nearest(const GrayImage& image, int factor);
RgbaImage scale_nearest(const RgbaImage& image, int factor);
// 255 - v for every pixel: dark ink on white.
GrayImage inverted(const GrayImage& image);

}  // namespace glyphscan
