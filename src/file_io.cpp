#include "glyphscan/file_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "glyphscan/error.hpp"

namespace glyphscan {

std::vector<std::uint8_t> read_file(const std::string& path, const char* what) {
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
    if (bytes.size() > kMaxInputFileBytes) {
      std::fclose(f);
      throw Error(std::string(what) + " file '" + path + "' is over the limit of " +
                  std::to_string(kMaxInputFileBytes) + " bytes");
    }
    if (n < sizeof chunk) break;
  }
  const bool failed = std::ferror(f);
  std::fclose(f);
  if (failed) throw Error("cannot read " + std::string(what) + " file '" + path + "'");
  return bytes;
}

static std::string parent_dir(const std::string& path) {
  const auto parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

void write_file_atomically(const std::string& path, const std::function<void(std::FILE*)>& write) {
  if (path.empty()) throw Error("output file name is empty");
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) throw Error("output '" + path + "' is a directory");

  if (exists && !S_ISREG(st.st_mode)) {  // a device or a pipe: write in place
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) throw Error("cannot write '" + path + "': " + std::strerror(errno));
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

  std::string tmp = path + ".tmp-XXXXXX";
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) throw Error("cannot write '" + path + "': " + std::strerror(errno));
  std::FILE* f = ::fdopen(fd, "wb");
  if (!f) {
    const int err = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    throw Error("cannot write '" + path + "': " + std::strerror(err));
  }
  auto fail = [&](const std::string& why) {
    ::unlink(tmp.c_str());
    throw Error("cannot write '" + path + "': " + why);
  };
  try {
    write(f);
  } catch (...) {
    std::fclose(f);
    ::unlink(tmp.c_str());
    throw;
  }
  if (std::fflush(f) != 0 || std::ferror(f) || ::fsync(::fileno(f)) != 0) {
    const int err = errno;
    std::fclose(f);
    fail(std::strerror(err));
  }
  if (std::fclose(f) != 0) fail(std::strerror(errno));
  // mkstemp creates the file 0600; give the result the usual permissions.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::chmod(tmp.c_str(), 0666 & ~mask);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail(std::strerror(errno));
}

void write_text_file(const std::string& path, const std::string& text) {
  write_file_atomically(path, [&](std::FILE* f) {
    if (std::fwrite(text.data(), 1, text.size(), f) != text.size())
      throw Error("cannot write '" + path + "': " + std::strerror(errno));
  });
}

}  // namespace glyphscan
