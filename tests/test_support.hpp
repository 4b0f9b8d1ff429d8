#pragma once
// Shared helpers for the tests: bundled font paths, temporary directories.
#include <filesystem>
#include <initializer_list>
#include <string>
#include <tuple>
#include <vector>

#include <ft2build.h>
#include FT_FREETYPE_H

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

// A fresh empty directory under the system temporary directory, removed when the object goes.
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
