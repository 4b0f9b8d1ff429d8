#pragma once
// PNG files through libpng: 8-bit gray and 8-bit RGBA out, anything libpng reads in (expanded to RGBA).
// Writing is atomic: the image goes to a temporary file beside the target, which is renamed into place
// only when every byte reached the disk, so a failed write never leaves a half-written or empty file.
// A target that exists and is not a regular file (a device such as /dev/full, a pipe) is written directly.
#include <array>
#include <string>

#include "glyphscan/image.hpp"

namespace glyphscan {

void write_png(const std::string& path, const GrayImage& image);
void write_png(const std::string& path, const RgbaImage& image);
// An 8-bit palette PNG: each pixel of `indices` names one of the 256 colours (with alpha, via tRNS).
void write_png(const std::string& path, const GrayImage& indices, const std::array<Rgba, 256>& palette);
RgbaImage read_png(const std::string& path);

}  // namespace glyphscan
