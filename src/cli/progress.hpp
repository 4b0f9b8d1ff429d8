#pragma once
// A progress bar with an estimate of the time left, on stderr, only when stderr is a terminal (quiet in
// pipes, logs and CI). Redraws at most a few times a second. `done` and `total` are units of work (compare
// weighs glyphs by their size), so only the fraction is shown; SIGINT and SIGTERM clear the line.
#include <chrono>
#include <cstddef>
#include <string>

namespace glyphscan::cli {

class Progress {
 public:
  explicit Progress(std::string label);
  ~Progress();
  void update(std::size_t done, std::size_t total);

 private:
  std::string label_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace glyphscan::cli
