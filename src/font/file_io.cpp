#include "glyphscan/font/file_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>

#include "glyphscan/raster/error.hpp"

namespace glyphscan {

std::vector<std::uint8_t> read_file(const std::string& path, const char* what, std::uintmax_t max_bytes) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw Error(std::string(what) + " file '" + path + "' does not exist");
  if (std::filesystem::is_directory(status))
    throw Error(std::string(what) + " file '" + path + "' is a directory");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw Error("cannot open " + std::string(what) + " file '" + path + "': " + std::strerror(errno));
  std::vector<std::uint8_t> bytes;
  std::uint8_t chunk[1 << 16];
  for (;;) {
    const std::size_t n = std::fread(chunk, 1, sizeof chunk, f);
    bytes.insert(bytes.end(), chunk, chunk + n);
    if (bytes.size() > max_bytes) {
      std::fclose(f);
      throw Error(std::string(what) + " file '" + path + "' is over the limit of " + std::to_string(max_bytes) + " bytes");
    }
    if (n < sizeof chunk) break;
  }
  const bool failed = std::ferror(f);
  std::fclose(f);
  if (failed) throw Error("cannot read " + std::string(what) + " file '" + path + "'");
  return bytes;
}

namespace {

// The temporaries of the writes under way, for the signal handler: fixed slots of fixed buffers, so that
// the handler reads nothing that is being allocated or freed. A slot is in use while `busy` is set.
constexpr int kTemporarySlots = 1024;  // an OutputBatch holds up to a few hundred (compare's pictures)
constexpr std::size_t kTemporaryPathMax = 1024;
struct TemporarySlot {
  std::atomic<bool> busy{false};
  char path[kTemporaryPathMax];
};
TemporarySlot g_temporaries[kTemporarySlots];

// Registers `path` for removal on a signal; returns the slot, or -1 when every slot is taken or the path
// is too long (the write then goes on unprotected, as before).
int register_temporary(const std::string& path) {
  if (path.size() >= kTemporaryPathMax) return -1;
  for (int i = 0; i < kTemporarySlots; ++i) {
    bool expected = false;
    if (!g_temporaries[i].busy.load() && g_temporaries[i].busy.compare_exchange_strong(expected, true)) {
      std::memcpy(g_temporaries[i].path, path.c_str(), path.size() + 1);
      std::atomic_signal_fence(std::memory_order_seq_cst);
      return i;
    }
  }
  return -1;
}

void release_temporary(int slot) {
  if (slot >= 0) g_temporaries[slot].busy.store(false);
}

std::atomic<const char*> g_signal_message{nullptr};

extern "C" void remove_temporaries_and_die(int signal_number) {
  for (TemporarySlot& slot : g_temporaries)
    if (slot.busy.load()) ::unlink(slot.path);
  if (const char* message = g_signal_message.load()) {
    const ssize_t written = ::write(STDERR_FILENO, message, std::strlen(message));
    (void)written;
  }
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

}  // namespace

void on_signal_write_to_stderr(const char* bytes) { g_signal_message.store(bytes); }

void remove_temporaries_on_signals() {
  struct sigaction action {};
  action.sa_handler = remove_temporaries_and_die;
  sigemptyset(&action.sa_mask);
  for (int s : {SIGINT, SIGTERM}) ::sigaction(s, &action, nullptr);
}

void refuse_overwriting_inputs(const std::string& output, const std::vector<std::string>& inputs) {
  struct stat out {};
  if (output.empty() || output == "-" || ::stat(output.c_str(), &out) != 0) return;  // nothing there to destroy
  for (const std::string& input : inputs) {
    struct stat in {};
    if (::stat(input.c_str(), &in) == 0 && in.st_dev == out.st_dev && in.st_ino == out.st_ino)
      throw Error("refusing to write '" + output + "': it is the input '" + input + "'");
  }
}

bool same_output(const std::string& a, const std::string& b) {
  if (a == "-" || b == "-") return a == b;
  if (std::filesystem::path(a).lexically_normal() == std::filesystem::path(b).lexically_normal()) return true;
  struct stat sa {}, sb {};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

static std::string parent_dir(const std::string& path) {
  const auto parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

static bool is_directory(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

void check_output_path(const std::string& path, bool directory) {
  if (path.empty()) throw Error("output file name is empty");
  if (path == "-") return;
  if (directory) {
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && !S_ISDIR(st.st_mode)) throw Error("'" + path + "' is not a directory");
    if (is_directory(path)) return;
  } else if (is_directory(path)) {
    throw Error("output '" + path + "' is a directory");
  }
  // A folder of outputs may be named with a trailing slash ("diffs/"): its parent is that of "diffs".
  std::string named = path;
  while (directory && named.size() > 1 && named.back() == '/') named.pop_back();
  const std::string dir = parent_dir(named);
  if (!is_directory(dir)) throw Error("cannot write '" + path + "': directory '" + dir + "' does not exist");
}

namespace {
thread_local OutputBatch* t_batch = nullptr;
}

OutputBatch::OutputBatch() : outer_(t_batch) { t_batch = this; }

OutputBatch::~OutputBatch() {
  t_batch = outer_;
  for (const Pending& p : pending_) {
    ::unlink(p.temporary.c_str());
    release_temporary(p.slot);
  }
}

std::vector<std::string> OutputBatch::commit() {
  t_batch = outer_;
  std::vector<std::string> written;
  for (std::size_t i = 0; i < pending_.size(); ++i) {
    const Pending& p = pending_[i];
    if (std::rename(p.temporary.c_str(), p.target.c_str()) != 0) {
      std::string message = "cannot write '" + p.target + "': " + std::strerror(errno);
      if (!written.empty()) message += "; written before it: " + std::to_string(written.size()) + " file" + (written.size() == 1 ? "" : "s") + " ('" + written.front() + "' first)";
      pending_.erase(pending_.begin(), pending_.begin() + static_cast<long>(i));
      throw Error(message);  // the destructor removes the temporaries not renamed
    }
    release_temporary(p.slot);
    written.push_back(p.target);
  }
  pending_.clear();
  return written;
}

void write_file_atomically(const std::string& path, const std::function<void(std::FILE*)>& write) {
  if (path.empty()) throw Error("output file name is empty");
  if (path == "-") {  // standard output
    write(stdout);
    if (std::fflush(stdout) != 0 || std::ferror(stdout)) throw Error(std::string("cannot write to standard output: ") + std::strerror(errno));
    return;
  }
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) throw Error("output '" + path + "' is a directory");

  if (exists && !S_ISREG(st.st_mode)) {  // a device or a pipe: write in place
    // A pipe that no process reads would block the open for ever: opened without blocking, it says so.
    const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK);
    if (fd < 0 && errno == ENXIO) throw Error("cannot write '" + path + "': no process is reading the pipe");
    if (fd < 0) throw Error("cannot write '" + path + "': " + std::strerror(errno));
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    std::FILE* f = ::fdopen(fd, "wb");
    if (!f) {
      const int err = errno;
      ::close(fd);
      throw Error("cannot write '" + path + "': " + std::strerror(err));
    }
    try {
      write(f);
    } catch (...) {
      std::fclose(f);
      throw;
    }
    const bool bad = std::fflush(f) != 0 || std::ferror(f);
    const int err = errno;
    if (std::fclose(f) != 0 || bad)
      throw Error("cannot write '" + path + "': " + std::strerror(bad ? err : errno));
    return;
  }

  const std::string dir = parent_dir(path);
  struct stat dst {};
  if (::stat(dir.c_str(), &dst) != 0 || !S_ISDIR(dst.st_mode))
    throw Error("cannot write '" + path + "': directory '" + dir + "' does not exist");

  // The temporary beside the target, named after it; a name near NAME_MAX (255 bytes) is shortened, so
  // that every name the file system takes can be written.
  constexpr std::size_t kNameMax = 255;
  const std::string suffix = ".tmp-XXXXXX";
  const std::string base = std::filesystem::path(path).filename().string();
  std::string tmp = base.size() + suffix.size() <= kNameMax ? path + suffix
                                                            : dir + "/" + base.substr(0, kNameMax - suffix.size()) + suffix;
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) throw Error("cannot write '" + path + "': cannot create a file in '" + dir + "' (" + std::strerror(errno) + ")");
  const int slot = register_temporary(tmp);
  auto remove_temporary = [&] {
    ::unlink(tmp.c_str());
    release_temporary(slot);
  };
  std::FILE* f = ::fdopen(fd, "wb");
  if (!f) {
    const int err = errno;
    ::close(fd);
    remove_temporary();
    throw Error("cannot write '" + path + "': " + std::strerror(err));
  }
  auto fail = [&](const std::string& why) {
    remove_temporary();
    throw Error("cannot write '" + path + "': " + why);
  };
  try {
    write(f);
  } catch (...) {
    std::fclose(f);
    remove_temporary();
    throw;
  }
  if (std::fflush(f) != 0 || std::ferror(f) || ::fsync(::fileno(f)) != 0) {
    const int err = errno;
    std::fclose(f);
    fail(std::strerror(err));
  }
  if (std::fclose(f) != 0) fail(std::strerror(errno));
  // mkstemp creates the file 0600; give the result the target's permissions, or the usual ones.
  mode_t mode = st.st_mode & 07777;
  if (!exists) {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  ::chmod(tmp.c_str(), mode);
  if (t_batch) {
    t_batch->pending_.push_back({tmp, path, slot});
    return;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail(std::strerror(errno));
  release_temporary(slot);
}

void write_text_file(const std::string& path, const std::string& text) {
  write_file_atomically(path, [&](std::FILE* f) {
    if (std::fwrite(text.data(), 1, text.size(), f) != text.size())
      throw Error("cannot write '" + path + "': " + std::strerror(errno));
  });
}

}  // namespace glyphscan
