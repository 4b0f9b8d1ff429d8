#include "glyphscan/raster/names.hpp"

#include <charconv>

namespace glyphscan {

std::string exact_number(double v) {
  if (v == 0) v = 0;  // -0 becomes 0
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general).ptr;
  return std::string(buf, end);
}

}  // namespace glyphscan
