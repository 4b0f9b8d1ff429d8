#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

#include "glyphscan/font/file_io.hpp"

namespace glyphscan::cli {

namespace {
constexpr int kBarWidth = 30;
constexpr auto kRedrawInterval = std::chrono::milliseconds(200);
}  // namespace

Progress::Progress(std::string label)
    : label_(std::move(label)), enabled_(::isatty(2) == 1), start_(std::chrono::steady_clock::now()), last_(start_) {}

Progress::~Progress() {
  if (!drawn_) return;
  on_signal_write_to_stderr(nullptr);
  std::fprintf(stderr, "\r\033[K");
}

void Progress::update(std::size_t done, std::size_t total) {
  if (!enabled_ || total == 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < total && now - last_ < kRedrawInterval) return;
  last_ = now;
  const double fraction = static_cast<double>(done) / total;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const int filled = static_cast<int>(fraction * kBarWidth);
  std::string bar(filled, '#');
  bar.resize(kBarWidth, '.');
  char eta[32] = "";
  if (done > 0 && done < total) std::snprintf(eta, sizeof eta, ", %.0f s left", elapsed / fraction - elapsed);
  std::fprintf(stderr, "\r%s [%s] %3.0f%%%s\033[K", label_.c_str(), bar.c_str(), 100 * fraction, eta);
  std::fflush(stderr);
  if (!drawn_) on_signal_write_to_stderr("\r\033[K");  // Ctrl-C leaves a clean line, not half a bar
  drawn_ = true;
}

}  // namespace glyphscan::cli
