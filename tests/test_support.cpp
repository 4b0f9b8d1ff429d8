#include "test_support.hpp"

#include <cstdlib>

namespace glyphscan::test {

TempDir::TempDir() {
  std::string tmpl = (std::filesystem::temp_directory_path() / "glyphscan-test-XXXXXX").string();
  dir_ = ::mkdtemp(tmpl.data());
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

int TempDir::entries() const {
  int n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir_)) ++n;
  return n;
}

}  // namespace glyphscan::test
