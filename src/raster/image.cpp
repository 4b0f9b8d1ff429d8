#include "glyphscan/raster/image.hpp"

#include <algorithm>

#include "glyphscan/raster/error.hpp"

namespace glyphscan {

void check_canvas_size(std::int64_t width, std::int64_t height) {
  if (width <= 0 || height <= 0)
    throw Error("canvas " + std::to_string(width) + "x" + std::to_string(height) + " is empty");
  if (width > kMaxCanvasSide || height > kMaxCanvasSide)
    throw Error("canvas " + std::to_string(width) + "x" + std::to_string(height) + " is over the limit of " +
                std::to_string(kMaxCanvasSide) + " pixels per side (libpng's limit for a PNG)");
  if (width > kMaxCanvasPixels || height > kMaxCanvasPixels || width * height > kMaxCanvasPixels)
    throw Error("canvas " + std::to_string(width) + "x" + std::to_string(height) +
                " is over the pixel budget of " + std::to_string(kMaxCanvasPixels) + " pixels");
}

GrayImage::GrayImage(int width, int height, std::uint8_t fill) : width_(width), height_(height) {
  check_canvas_size(width, height);
  pixels_.assign(static_cast<std::size_t>(width) * height, fill);
}

void GrayImage::fill(std::uint8_t v) { std::fill_n(pixels_.begin(), pixel_count(), v); }

void GrayImage::reset(int width, int height) {
  resize(width, height);
  fill(0);
}

// Growing only: a vector's resize would clear what it adds, and then shrink on the next smaller glyph.
void GrayImage::resize(int width, int height) {
  check_canvas_size(width, height);
  width_ = width;
  height_ = height;
  if (pixels_.size() < pixel_count()) pixels_.resize(pixel_count());
}

RgbaImage::RgbaImage(int width, int height, Rgba fill) : width_(width), height_(height) {
  check_canvas_size(width, height);
  pixels_.assign(static_cast<std::size_t>(width) * height, fill);
}

namespace {

template <class Image>
Image scaled_nearest(const Image& image, int factor) {
  if (factor < 1) throw Error("scale factor " + std::to_string(factor) + " must be at least 1");
  check_canvas_size(std::int64_t{image.width()} * factor, std::int64_t{image.height()} * factor);
  Image out(image.width() * factor, image.height() * factor);
  for (int y = 0; y < out.height(); ++y)
    for (int x = 0; x < out.width(); ++x) out.at(x, y) = image.at(x / factor, y / factor);
  return out;
}

}  // namespace

GrayImage scale_nearest(const GrayImage& image, int factor) { return scaled_nearest(image, factor); }
RgbaImage scale_nearest(const RgbaImage& image, int factor) { return scaled_nearest(image, factor); }

GrayImage inverted(const GrayImage& image) {
  GrayImage out = image;
  for (std::uint8_t& v : out.pixels()) v = static_cast<std::uint8_t>(255 - v);
  return out;
}

}  // namespace glyphscan
