#pragma once
// One function per subcommand; each parses its own arguments and returns the process exit status
// (0 success, 1 a check failed, 2 is reserved for errors, which are thrown as glyphscan::Error).
#include <span>
#include <string>

namespace glyphscan::cli {

int run_atlas(std::span<const std::string> args);
int run_glyph(std::span<const std::string> args);
int run_bench(std::span<const std::string> args);
int run_compare(std::span<const std::string> args);
int run_curve(std::span<const std::string> args);
int run_diff(std::span<const std::string> args);
int run_info(std::span<const std::string> args);
int run_inspect(std::span<const std::string> args);
int run_lint(std::span<const std::string> args);
int run_render(std::span<const std::string> args);

}  // namespace glyphscan::cli
