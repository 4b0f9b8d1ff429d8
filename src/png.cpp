// PNG through libpng. libpng reports errors by longjmp; the setjmp/longjmp stays inside this file and
// every function here turns it into a glyphscan::Error before any C++ frame is unwound.
#include "glyphscan/png.hpp"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <vector>

#include "glyphscan/error.hpp"
#include "glyphscan/file_io.hpp"

namespace glyphscan {
namespace {

constexpr std::size_t kMessageSize = 256;  // room for one libpng message

// libpng's error callback: keep the message for our Error, then return to the setjmp point.
void png_error_to_buffer(png_structp png, png_const_charp msg) {
  std::snprintf(static_cast<char*>(png_get_error_ptr(png)), kMessageSize, "%s", msg);
  png_longjmp(png, 1);
}
void png_warning_ignored(png_structp, png_const_charp) {}

// Writes one PNG to f; returns false when libpng failed (its message is in `why`).
bool write_png_stream(std::FILE* f, int width, int height, int color_type, const std::uint8_t* pixels,
                      std::size_t stride, char* why, const std::array<Rgba, 256>* palette) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, why, png_error_to_buffer, png_warning_ignored);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, color_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // Level 1: coverage images compress almost as well as at level 6, several times faster.
  png_set_compression_level(png, 1);
  if (palette) {
    png_color colours[256];
    png_byte alpha[256];
    for (int i = 0; i < 256; ++i) {
      colours[i] = {(*palette)[i].r, (*palette)[i].g, (*palette)[i].b};
      alpha[i] = (*palette)[i].a;
    }
    png_set_PLTE(png, info, colours, 256);
    png_set_tRNS(png, info, alpha, 256, nullptr);
  }
  // Palette indices are labels, not intensities: no filter (as the PNG spec advises) compresses them 8%
  // smaller than Sub, at the same speed (100 KB of text at 16 px: 3.66 MB against 3.96 MB).
  png_set_filter(png, PNG_FILTER_TYPE_BASE, palette ? PNG_FILTER_NONE : PNG_FILTER_SUB);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) png_write_row(png, pixels + static_cast<std::size_t>(y) * stride);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return !std::ferror(f);
}

void write_png_file(const std::string& path, int width, int height, int color_type, const std::uint8_t* pixels,
                    std::size_t stride, const std::array<Rgba, 256>* palette = nullptr) {
  write_file_atomically(path, [&](std::FILE* f) {
    char why[kMessageSize] = "write error";
    if (!write_png_stream(f, width, height, color_type, pixels, stride, why, palette))
      throw Error("cannot write '" + path + "': " + (std::ferror(f) ? std::strerror(errno) : why));
  });
}

}  // namespace

void write_png(const std::string& path, const GrayImage& image) {
  write_png_file(path, image.width(), image.height(), PNG_COLOR_TYPE_GRAY, image.pixels().data(),
                 static_cast<std::size_t>(image.width()));
}

void write_png(const std::string& path, const RgbaImage& image) {
  write_png_file(path, image.width(), image.height(), PNG_COLOR_TYPE_RGBA,
                 reinterpret_cast<const std::uint8_t*>(image.pixels().data()),
                 static_cast<std::size_t>(image.width()) * 4);
}

void write_png(const std::string& path, const GrayImage& indices, const std::array<Rgba, 256>& palette) {
  write_png_file(path, indices.width(), indices.height(), PNG_COLOR_TYPE_PALETTE, indices.pixels().data(),
                 static_cast<std::size_t>(indices.width()), &palette);
}

RgbaImage read_png(const std::string& path) {
  const std::vector<std::uint8_t> bytes = read_file(path, "PNG");
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&img, bytes.data(), bytes.size()))
    throw Error("'" + path + "' is not a readable PNG: " + img.message);
  try {
    check_canvas_size(img.width, img.height);
  } catch (const Error& e) {
    png_image_free(&img);
    throw Error("'" + path + "': " + e.what());
  }
  img.format = PNG_FORMAT_RGBA;
  RgbaImage out(static_cast<int>(img.width), static_cast<int>(img.height));
  if (!png_image_finish_read(&img, nullptr, out.pixels().data(), 0, nullptr))
    throw Error("'" + path + "' is not a readable PNG: " + img.message);
  return out;
}

}  // namespace glyphscan
