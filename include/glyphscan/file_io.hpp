#pragma once
// Reading input files with clear one-line errors, and writing output files atomically.
// Every output glyphscan writes (PNG, JSON, SVG) goes through write_file_atomically: the bytes go to a
// temporary file beside the target, which is renamed into place only after a successful flush and close,
// so a failure leaves neither a half-written file nor the temporary behind. A target that exists and is
// not a regular file (a device such as /dev/full, a pipe) is written directly, since renaming over it
// would replace the device; its write errors are still reported.
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace glyphscan {

inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{1} << 30;  // 1 GiB

// The whole file; throws Error naming `path` when it is missing, a directory, unreadable or too large.
// `what` names the kind of file in messages ("font", "text").
std::vector<std::uint8_t> read_file(const std::string& path, const char* what);

void write_file_atomically(const std::string& path, const std::function<void(std::FILE*)>& write);
void write_text_file(const std::string& path, const std::string& text);

}  // namespace glyphscan
