#pragma once
// Reading input files with clear one-line errors, and writing output files atomically, never over an
// input and never leaving a temporary behind, not even on SIGINT or SIGTERM.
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

// An existing target keeps its permission bits.
void write_file_atomically(const std::string& path, const std::function<void(std::FILE*)>& write);
void write_text_file(const std::string& path, const std::string& text);

// Throws Error when `output` is one of `inputs`: the same file by device and inode, so that symbolic and
// hard links to an input count too. For commands to call before any work.
void refuse_overwriting_inputs(const std::string& output, const std::vector<std::string>& inputs);

// Installs handlers for SIGINT and SIGTERM that remove the temporaries of writes under way and then let
// the signal end the process as it would have (exit status 130 and 143 for a shell), so that the targets
// stay as they were.
void remove_temporaries_on_signals();

}  // namespace glyphscan
