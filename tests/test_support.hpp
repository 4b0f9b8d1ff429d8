#pragma once
// Shared helpers for the tests: bundled font paths, temporary directories.
#include <filesystem>
#include <string>

namespace glyphscan::test {

inline std::string font_path(const char* file) { return std::string(GLYPHSCAN_SOURCE_DIR) + "/fonts/" + file; }
inline const char* const kDejaVu = "DejaVuSans.ttf";
inline const char* const kCantarell = "Cantarell-Regular.otf";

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
