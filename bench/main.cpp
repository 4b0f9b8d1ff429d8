// glyphscan-bench: `glyphscan bench` with the other rasterizers (--peers) and the allocation counter built
// in. Made by the build for the tests and for measuring; cmake --install never installs it.
#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "commands.hpp"
#include "glyphscan/font/file_io.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/utf8.hpp"

int main(int argc, char** argv) {
  glyphscan::remove_temporaries_on_signals();
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    return glyphscan::cli::run_bench(args);
  } catch (const glyphscan::Error& e) {
    std::fprintf(stderr, "glyphscan-bench: %s\n", glyphscan::printable(e.what()).c_str());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "glyphscan-bench: out of memory\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glyphscan-bench: %s\n", glyphscan::printable(e.what()).c_str());
    return 2;
  }
}
