// A shape filled exactly with the rasterizer alone (glyphscan::raster: no other library at all).
#include <glyphscan/raster/raster.hpp>

int main() {
  glyphscan::Outline ring;  // pixels, y down; each contour closes itself
  ring.move_to({2, 2});     // a square ...
  ring.line_to({18, 2});
  ring.line_to({18, 18});
  ring.line_to({2, 18});
  ring.move_to({6, 6});     // ... with a hole going the other way round, its lower side a curve
  ring.line_to({6, 14});
  ring.quad_to({10, 18}, {14, 14});
  ring.line_to({14, 6});
  glyphscan::GrayImage canvas(20, 20);
  glyphscan::Renderer().render(ring, 0.1, canvas);  // curves to within 0.1 px, then each pixel's exact area
  return canvas.at(4, 4) == 255 && canvas.at(10, 10) == 0 ? 0 : 1;
}
