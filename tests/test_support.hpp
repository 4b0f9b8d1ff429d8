#pragma once
// Shared helpers for the tests: bundled font paths, temporary directories.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include <ft2build.h>
#include FT_FREETYPE_H

#include "glyphscan/font/font.hpp"
#include "glyphscan/font/freetype.hpp"
#include "glyphscan/raster/flatten.hpp"
#include "glyphscan/raster/image.hpp"
#include "glyphscan/raster/raster.hpp"

namespace glyphscan::test {

inline std::string font_path(const char* file) { return std::string(GLYPHSCAN_SOURCE_DIR) + "/fonts/" + file; }
inline const char* const kDejaVu = "DejaVuSans.ttf";
inline const char* const kCantarell = "Cantarell-Regular.otf";

// A FreeType outline made by hand: contours of (x, y, tag) points, 26.6 or font units as the test wants.
struct HandOutline {
  std::vector<FT_Vector> points;
  std::vector<char> tags;
  std::vector<short> ends;
  FT_Outline ft{};
  HandOutline(std::initializer_list<std::initializer_list<std::tuple<long, long, char>>> contours) {
    for (const auto& c : contours) {
      for (auto [x, y, t] : c) {
        points.push_back({x, y});
        tags.push_back(t);
      }
      ends.push_back(static_cast<short>(points.size() - 1));
    }
    ft.n_points = static_cast<short>(points.size());
    ft.n_contours = static_cast<short>(ends.size());
    ft.points = points.data();
    ft.tags = tags.data();
    ft.contours = ends.data();
  }
};
inline constexpr char kOn = FT_CURVE_TAG_ON, kConic = FT_CURVE_TAG_CONIC, kCubic = FT_CURVE_TAG_CUBIC;

// A random FreeType outline for the decomposition tests, with a random canvas placement: 1 to 9 points in
// 26.6 within +-1000, random tags (on, conic, cubic, and 3, which FreeType also takes as cubic), in 1 to 3
// contours; with `end_past_points`, one outline in eight has a contour end past its points. It owns the
// arrays `ft` points into, so it moves but does not copy.
struct TagSoup {
  std::vector<FT_Vector> points;
  std::vector<char> tags;
  std::vector<short> ends;
  FT_Outline ft{};
  Placement place;
  TagSoup(std::mt19937& rng, bool end_past_points) {
    const int n = 1 + static_cast<int>(rng() % 9), contours = 1 + static_cast<int>(rng() % std::min(n, 3));
    points.resize(n);
    tags.resize(n);
    ends.resize(contours);
    for (int i = 0; i < n; ++i) {
      points[i] = {static_cast<FT_Pos>(rng() % 2001) - 1000, static_cast<FT_Pos>(rng() % 2001) - 1000};
      tags[i] = static_cast<char>(rng() % 4);
    }
    for (int c = 0; c < contours; ++c) ends[c] = static_cast<short>(c + 1 == contours ? n - 1 : (n - 1) * (c + 1) / contours);
    if (end_past_points && rng() % 8 == 0) ends[0] = static_cast<short>(n + 2);
    ft.n_points = static_cast<short>(n);
    ft.n_contours = static_cast<short>(contours);
    ft.points = points.data();
    ft.tags = tags.data();
    ft.contours = ends.data();
    place = {10, 10, {static_cast<std::int64_t>(rng() % 1000) - 500, static_cast<std::int64_t>(rng() % 1000) - 500}};
  }
  TagSoup(const TagSoup&) = delete;
  TagSoup& operator=(const TagSoup&) = delete;
};

// For the filler's tests: an axis-aligned box (reversed: the other direction), a set of polygons, an
// image's ink in pixels, a coverage as a level of 255, and a fill into a new canvas.
inline std::vector<Vec2> box(double x0, double y0, double x1, double y1, bool reversed = false) {
  if (reversed) return {{x0, y0}, {x0, y1}, {x1, y1}, {x1, y0}};
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}
inline Polygons polygons(std::initializer_list<std::vector<Vec2>> list) {
  Polygons p;
  for (const auto& poly : list) {
    p.points.insert(p.points.end(), poly.begin(), poly.end());
    p.ends.push_back(static_cast<std::uint32_t>(p.points.size()));
  }
  return p;
}
inline double ink(const GrayImage& img) {
  double s = 0;
  for (auto v : img.pixels()) s += v;
  return s / 255.0;
}
inline int level(double coverage) { return static_cast<int>(std::lround(coverage * 255)); }
// The polygons filled into a new w x h canvas.
inline GrayImage filled(const Polygons& p, FillRule rule, int w, int h, Overlap overlap = Overlap::Unknown) {
  GrayImage img(w, h);
  Rasterizer().fill(p, rule, img, overlap);
  return img;
}

// A fresh empty directory under the system temporary directory, removed when the object goes.
// A file's bytes as text ("" when it cannot be read).
inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  const std::filesystem::path& dir() const { return dir_; }
  // Number of entries in the directory (to prove that nothing was left behind).
  int entries() const;

 private:
  std::filesystem::path dir_;
};

}  // namespace glyphscan::test
