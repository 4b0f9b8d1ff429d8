#pragma once
// Other rasterizers on the same FreeType outlines, for `glyphscan bench --peers`: each decomposes the
// outline itself (FT_Outline_Decompose into its own path type, as a program using it would) and fills it
// into a canvas of the glyph's placement. Those not found when glyphscan was configured are listed as
// missing, with the Debian package that brings them.
#include <memory>
#include <string>
#include <vector>

#include "glyphscan/font/font.hpp"
#include "glyphscan/font/freetype.hpp"
#include "glyphscan/raster/image.hpp"

namespace glyphscan::cli {

class Peer {
 public:
  virtual ~Peer() = default;
  virtual const char* name() const = 0;
  // What it does, in a line: fill rule, flattening, coverage, what it clears.
  virtual const char* does() const = 0;
  // Fills the outline (26.6, y up, relative to the pen) on the canvas of `place`, into its own buffer.
  virtual void render(const FT_Outline& ft, const Placement& place) = 0;
  // The last render's coverage (0 no ink, 255 full), outside the timing.
  virtual void result(GrayImage& out) const = 0;
};

struct MissingPeer {
  std::string name, why;  // "cairo", "libcairo2-dev was not found when glyphscan was configured"
};

// Every peer built in, in the order of the table, and those that are not.
std::vector<std::unique_ptr<Peer>> make_peers();
std::vector<MissingPeer> missing_peers();

}  // namespace glyphscan::cli
