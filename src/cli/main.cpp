// glyphscan: one executable, thin subcommands over the library.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "commands.hpp"
#include "glyphscan/font/file_io.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/utf8.hpp"

namespace {

struct Subcommand {
  const char* name;
  int (*run)(std::span<const std::string>);
  const char* summary;
};

constexpr Subcommand kCommands[] = {
    {"render", glyphscan::cli::run_render, "render text to a PNG: shaped, laid out, composited through our pipeline"},
    {"glyph", glyphscan::cli::run_glyph, "render one glyph to a PNG with our pipeline or FreeType's"},
    {"atlas", glyphscan::cli::run_atlas, "pack a character set's glyphs (coverage or distance fields) into one PNG with a JSON or BMFont layout"},
    {"compare", glyphscan::cli::run_compare, "compare our rasterization with FreeType's over whole fonts and sizes"},
    {"diff", glyphscan::cli::run_diff, "compare two fonts, or two versions of one: glyphs, code points, outlines, metrics, renders, shaped words"},
    {"info", glyphscan::cli::run_info, "what a font holds: names, metrics, coverage, scripts, features, axes, colour, licence"},
    {"inspect", glyphscan::cli::run_inspect, "list or draw a glyph's control points, segments and metrics"},
    {"lint", glyphscan::cli::run_lint, "check outlines: direction, kinks, self-intersections, overlaps, extrema, degenerate parts"},
    {"curve", glyphscan::cli::run_curve, "draw Bezier, Hermite, Catmull-Rom and Chaikin curves like the lecture's figures"},
    {"bench", glyphscan::cli::run_bench, "time our pipeline against FreeType's rasterizer per pixel size"},
};

void print_usage(std::FILE* to) {
  std::fprintf(to,
               "usage: glyphscan <command> [options]\n\n"
               "glyphscan renders font glyphs through its own Bezier flattening and exact-area scanline filler,\n"
               "and checks them against FreeType's rasterizer.\n\ncommands:\n");
  for (const Subcommand& c : kCommands) std::fprintf(to, "  %-10s %s\n", c.name, c.summary);
  std::fprintf(to, "\n'glyphscan <command> --help' describes a command's options. Exit status: 0 success,\n"
                   "1 a check found failures, 2 bad input or usage.\n");
}

}  // namespace

int main(int argc, char** argv) {
  glyphscan::remove_temporaries_on_signals();
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    print_usage(stderr);
    return 2;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_usage(stdout);
    return 0;
  }
  if (args[0] == "--version") {
    std::printf("glyphscan %s\n", GLYPHSCAN_VERSION);
    return 0;
  }
  for (const Subcommand& c : kCommands) {
    if (args[0] != c.name) continue;
    try {
      return c.run(std::span<const std::string>(args).subspan(1));
    } catch (const glyphscan::Error& e) {
      std::fprintf(stderr, "glyphscan %s: %s\n", c.name, glyphscan::printable(e.what()).c_str());
      return 2;
    } catch (const std::bad_alloc&) {
      std::fprintf(stderr, "glyphscan %s: out of memory\n", c.name);
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "glyphscan %s: %s\n", c.name, glyphscan::printable(e.what()).c_str());
      return 2;
    }
  }
  std::fprintf(stderr, "glyphscan: unknown command '%s' (see glyphscan --help)\n", args[0].c_str());
  return 2;
}
