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

// The whole file; throws Error naming `path` when it is missing, a directory, unreadable or over
// `max_bytes`. `what` names the kind of file in messages ("font", "text").
std::vector<std::uint8_t> read_file(const std::string& path, const char* what, std::uintmax_t max_bytes = kMaxInputFileBytes);

// An existing target keeps its permission bits. Inside an OutputBatch, the rename waits for its commit().
// "-" writes to standard output.
void write_file_atomically(const std::string& path, const std::function<void(std::FILE*)>& write);
void write_text_file(const std::string& path, const std::string& text);

// All or nothing for a command with several outputs: while a batch is alive on this thread, each write
// leaves its finished temporary beside its target, and commit() renames them all into place. A batch that
// ends without commit() (an error on the way) removes its temporaries, so every target stays as it was.
// Writes to devices and pipes cannot wait and go through at once, as outside a batch.
class OutputBatch {
 public:
  OutputBatch();
  ~OutputBatch();
  OutputBatch(const OutputBatch&) = delete;
  OutputBatch& operator=(const OutputBatch&) = delete;
  // Renames every output into place; returns their paths, in the order they were made.
  std::vector<std::string> commit();

 private:
  friend void write_file_atomically(const std::string&, const std::function<void(std::FILE*)>&);
  struct Pending {
    std::string temporary, target;
    int slot;
  };
  std::vector<Pending> pending_;
  OutputBatch* outer_;
};

// Throws Error before any work when an output cannot be written where it is asked for: its directory is
// missing, or the path is a directory. With `directory`, the path is a folder of outputs: it exists as a
// directory or its parent does.
void check_output_path(const std::string& path, bool directory = false);

// Whether two output paths name one file: the same path once normalised, the same existing file (device and
// inode, through links), or both standard output ("-").
bool same_output(const std::string& a, const std::string& b);

// Throws Error when `output` is one of `inputs`: the same file by device and inode, so that symbolic and
// hard links to an input count too. For commands to call before any work.
void refuse_overwriting_inputs(const std::string& output, const std::vector<std::string>& inputs);

// Installs handlers for SIGINT and SIGTERM that remove the temporaries of writes under way and then let
// the signal end the process as it would have (exit status 130 and 143 for a shell), so that the targets
// stay as they were.
void remove_temporaries_on_signals();
// Bytes the signal handler writes to stderr before it ends the process (a progress bar clears its line);
// nullptr for none. The string must outlive its use.
void on_signal_write_to_stderr(const char* bytes);

}  // namespace glyphscan
