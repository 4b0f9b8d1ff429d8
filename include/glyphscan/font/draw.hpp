#pragma once
// Drawings: a Scene of primitives in pixel coordinates (y down) with colours, painted in order. It renders
// to a PNG through glyphscan's own pipeline (a round-join stroker and dots built as polygons, filled by our
// scanline filler, labels set in the bundled font through our outline pipeline) or writes the same
// drawing as SVG. `glyphscan curve` and `glyphscan inspect` draw through it.
#include <string>
#include <vector>

#include "glyphscan/raster/flatten.hpp"
#include "glyphscan/raster/image.hpp"
#include "glyphscan/raster/outline.hpp"

namespace glyphscan {

// Polygon approximations: a circle of radius r as a regular polygon whose edges stay within
// kDrawTolerancePx of the true circle; outlines are flattened to the same tolerance.
inline constexpr double kDrawTolerancePx = 0.02;

// The stroke of a polyline: every segment a capsule (a rectangle with half-discs on its ends), so joins
// and caps are round. Returned as one polygon per capsule, all counter-clockwise.
Polygons stroke_polyline(const std::vector<Vec2>& points, double width, bool closed);
// A circle as a closed polygon (counter-clockwise in y-up terms).
std::vector<Vec2> circle_polygon(Vec2 centre, double radius);
// Dashes of a polyline: runs of `on` length separated by gaps of `off`.
std::vector<std::vector<Vec2>> dash_polyline(const std::vector<Vec2>& points, double on, double off);

// The advance width of a label as Scene sets it (the bundled font at `size_px`), for laying labels out.
double label_width(const std::string& text, double size_px);

// The largest SVG a Scene writes (text of a megabyte, or thousands of colour layers, would pass it).
inline constexpr std::size_t kMaxSvgBytes = std::size_t{1} << 30;  // 1 GiB, as the report pages

class Scene {
 public:
  Scene(int width, int height, Rgba background);

  void stroke(std::vector<Vec2> points, double width, Rgba color, bool closed = false, bool dashed = false);
  void fill(Outline outline, Rgba color);
  void dot(Vec2 centre, double radius, Rgba fill, Rgba ring = {}, double ring_width = 0);
  void label(Vec2 baseline_start, std::string text, double size_px, Rgba color);
  // A picture (straight alpha) with its top left corner at a whole pixel; embedded as PNG in SVG.
  void image(int left, int top, RgbaImage pixels);

  int width() const { return width_; }
  int height() const { return height_; }
  RgbaImage render() const;
  // Throws Error when the document would pass max_bytes (checked as it grows, so that it never does).
  std::string svg(std::size_t max_bytes = kMaxSvgBytes) const;
  // SVG or PNG, atomically like every output ("-": standard output).
  void write(const std::string& path, bool svg) const;

 private:
  // One primitive; which fields mean something depends on the kind.
  struct Item {
    enum class Kind { Stroke, Fill, Dot, Label, Image } kind;
    std::vector<Vec2> points;  // Stroke
    Outline outline;           // Fill
    Vec2 at;                   // Dot centre, Label baseline start
    double size = 0;           // Stroke width, Dot radius, Label pixel size
    Rgba color, ring;          // ring: Dot outline colour
    double ring_width = 0;
    bool closed = false, dashed = false;
    std::string text;
    RgbaImage pixels;          // Image, at `at`
  };
  int width_, height_;
  Rgba background_;
  std::vector<Item> items_;
};

}  // namespace glyphscan
