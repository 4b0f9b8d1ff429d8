#pragma once
// PNG files through libpng (the container) and zlib (the image data, compressed in parallel bands): 8-bit
// gray, gray+alpha, RGB or RGBA out, the fewest channels that hold the picture's colours exactly (gray text
// on an opaque background loads as gray levels in numpy and Pillow); anything libpng reads in (expanded to
// RGBA).
// Writing is atomic: the image goes to a temporary file beside the target, which is renamed into place
// only when every byte reached the disk, so a failed write never leaves a half-written or empty file.
// A target that exists and is not a regular file (a device such as /dev/full, a pipe) is written directly.
#include <array>
#include <span>
#include <string>
#include <vector>

#include "glyphscan/raster/image.hpp"

namespace glyphscan {

// `jobs` threads compress the image data (in bands of 512 KiB; the file is the same for any number of jobs).
void write_png(const std::string& path, const GrayImage& image, int jobs = 1);
// The PNG file's bytes in memory (for an image embedded in an SVG or a report page).
std::vector<std::uint8_t> encode_png(const RgbaImage& image);
std::vector<std::uint8_t> encode_png(const GrayImage& image);
// As gray, gray+alpha, RGB or RGBA: the fewest channels that hold every pixel exactly.
void write_png(const std::string& path, const RgbaImage& image, int jobs = 1);
// The picture whose pixel is palette[index] (text: a colour per coverage level), as gray, gray+alpha, RGB or
// RGBA: the fewest channels that hold the palette's colours exactly.
void write_png(const std::string& path, const GrayImage& indices, const std::array<Rgba, 256>& palette, int jobs = 1);
RgbaImage read_png(const std::string& path);
// The picture as a data: URI ("data:image/png;base64,..."), for SVG and HTML that carry their pictures.
std::string png_data_uri(const RgbaImage& image);

// A field of floats (a distance field: raster/distance.hpp) as a file, atomically like every output: PFM
// ("Pf", one channel, little-endian, rows bottom to top as the format has them) or NumPy's .npy (float32,
// shape (height, width), rows top to bottom).
void write_pfm(const std::string& path, int width, int height, std::span<const float> values);
void write_npy(const std::string& path, int width, int height, std::span<const float> values);

}  // namespace glyphscan
