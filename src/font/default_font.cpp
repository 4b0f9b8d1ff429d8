// The bundled DejaVu Sans, embedded with the assembler's .incbin so that glyphscan works from any
// directory; CMake passes the font's absolute path and marks this file as depending on it.
#include <cstdint>
#include <span>

#include "glyphscan/font/font.hpp"

#ifndef GLYPHSCAN_DEFAULT_FONT_PATH
#error "GLYPHSCAN_DEFAULT_FONT_PATH must name the font file to embed"
#endif

asm(".section .rodata\n"
    ".balign 16\n"
    ".global glyphscan_default_font_begin\n"
    "glyphscan_default_font_begin:\n"
    ".incbin \"" GLYPHSCAN_DEFAULT_FONT_PATH "\"\n"
    ".global glyphscan_default_font_end\n"
    "glyphscan_default_font_end:\n"
    ".previous\n");

extern "C" const std::uint8_t glyphscan_default_font_begin[];
extern "C" const std::uint8_t glyphscan_default_font_end[];

namespace glyphscan {

std::span<const std::uint8_t> default_font_bytes() {
  return {glyphscan_default_font_begin, glyphscan_default_font_end};
}

}  // namespace glyphscan
