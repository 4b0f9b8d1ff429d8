// PNG through libpng. libpng reports errors by longjmp; the setjmp/longjmp stays inside this file and
// every function here turns it into a glyphscan::Error before any C++ frame is unwound.
#include "glyphscan/font/png.hpp"

#include <unistd.h>

#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

#include "glyphscan/font/file_io.hpp"
#include "glyphscan/font/parallel.hpp"
#include "glyphscan/raster/error.hpp"

namespace glyphscan {
namespace {

constexpr std::size_t kMessageSize = 256;  // room for one libpng message

// libpng's error callback: keep the message for our Error, then return to the setjmp point.
void png_error_to_buffer(png_structp png, png_const_charp msg) {
  std::snprintf(static_cast<char*>(png_get_error_ptr(png)), kMessageSize, "%s", msg);
  png_longjmp(png, 1);
}
void png_warning_ignored(png_structp, png_const_charp) {}

// The image data of a PNG (the contents of its IDAT chunks) is one zlib stream of the rows, each row a
// filter-type byte and the filtered bytes. It is compressed here rather than by libpng so that it can be
// compressed in parallel, the way pigz does: the rows are cut into bands of about kBandBytes, each band is
// deflated on its own (primed with the 32 KiB before it, so the ratio barely changes), ended by a sync
// flush on a byte boundary, and the bands are concatenated under one zlib header and one Adler-32. The bands
// do not depend on the number of threads, so the file is the same for any --jobs.
constexpr std::size_t kBandBytes = std::size_t{512} << 10;
constexpr std::size_t kWindowBytes = std::size_t{32} << 10;  // deflate's window: the dictionary of a band
// Level 1: coverage images compress almost as well as at level 6, several times faster.
constexpr int kCompressionLevel = 1;

struct Rows {
  const std::uint8_t* pixels;
  std::size_t stride;     // bytes from one row to the next
  std::size_t row_bytes;  // bytes of pixels per row, as written
  int height;
  int bytes_per_pixel;    // as written
  // When set, each source byte is a level whose written bytes are levels[v] (text's colour per coverage
  // level): expanded band by band as the rows are filtered, in the compressing threads, with no copy of the
  // whole picture.
  const std::uint8_t (*levels)[4] = nullptr;
};

// Appends rows [y0, y1) as the PNG stream has them: the filter type, then the filtered bytes. Pictures take
// Sub (neighbours are alike); text's levels take None, 3% smaller on a paragraph at the same speed (its
// pixels are mostly runs of the background, which deflate finds either way).
void filter_rows(const Rows& r, int y0, int y1, std::vector<std::uint8_t>& out) {
  for (int y = y0; y < y1; ++y) {
    const std::uint8_t* row = r.pixels + static_cast<std::size_t>(y) * r.stride;
    out.push_back(r.levels ? 0 : 1);  // filter type None for text levels, Sub for pictures
    const std::size_t at = out.size();
    if (r.levels) {
      const std::size_t n = static_cast<std::size_t>(r.bytes_per_pixel);
      out.resize(at + r.row_bytes);
      std::uint8_t* to = out.data() + at;
      for (std::size_t x = 0; x < r.row_bytes / n; ++x, to += n) std::memcpy(to, r.levels[row[x]], n);
    } else {
      out.insert(out.end(), row, row + r.row_bytes);
    }
    if (r.levels) continue;
    // Sub in place, from the right: each byte minus its left neighbour, which is not yet changed.
    std::uint8_t* written = out.data() + at;
    for (std::size_t i = r.row_bytes; i-- > static_cast<std::size_t>(r.bytes_per_pixel);)
      written[i] = static_cast<std::uint8_t>(written[i] - written[i - r.bytes_per_pixel]);
  }
}

struct Band {
  std::vector<std::uint8_t> deflated;
  uLong adler = 0;       // Adler-32 of the band's stream bytes
  std::size_t size = 0;  // stream bytes before compression
};

// One thread's compressor: a raw deflate stream (no zlib header; the bands share one) reset for each band,
// and the buffers of a band's filtered rows and of its compressed bytes.
class BandCompressor {
 public:
  BandCompressor() {
    if (deflateInit2(&z_, kCompressionLevel, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) throw Error("zlib: out of memory");
  }
  ~BandCompressor() { deflateEnd(&z_); }
  BandCompressor(const BandCompressor&) = delete;
  BandCompressor& operator=(const BandCompressor&) = delete;

  Band compress(const Rows& r, int y0, int y1, bool last) {
    deflateReset(&z_);
    if (y0 > 0) {  // the window the band would have seen in one long stream
      raw_.clear();
      const int rows_before = static_cast<int>(std::min<std::size_t>(y0, kWindowBytes / (r.row_bytes + 1) + 1));
      filter_rows(r, y0 - rows_before, y0, raw_);
      const std::size_t n = std::min(raw_.size(), kWindowBytes);
      deflateSetDictionary(&z_, raw_.data() + raw_.size() - n, static_cast<uInt>(n));
    }
    raw_.clear();
    filter_rows(r, y0, y1, raw_);
    Band band;
    band.size = raw_.size();
    band.adler = adler32(adler32(0, nullptr, 0), raw_.data(), static_cast<uInt>(raw_.size()));
    out_.resize(std::max<std::size_t>(out_.size(), deflateBound(&z_, static_cast<uLong>(raw_.size())) + 64));
    z_.next_in = raw_.data();
    z_.avail_in = static_cast<uInt>(raw_.size());
    z_.total_out = 0;
    for (;;) {
      z_.next_out = out_.data() + z_.total_out;
      z_.avail_out = static_cast<uInt>(out_.size() - z_.total_out);
      const int status = deflate(&z_, last ? Z_FINISH : Z_SYNC_FLUSH);
      if (status == Z_STREAM_END || (!last && status == Z_OK && z_.avail_in == 0 && z_.avail_out > 0)) break;
      if (status != Z_OK && status != Z_BUF_ERROR) throw Error("zlib: deflate failed");
      out_.resize(out_.size() * 2);
    }
    band.deflated.assign(out_.begin(), out_.begin() + static_cast<std::ptrdiff_t>(z_.total_out));
    return band;
  }

 private:
  z_stream z_{};
  std::vector<std::uint8_t> raw_, out_;  // reused: large buffers are the costly allocations
};

// The zlib stream of every row, compressed by up to `jobs` threads: the bands in order, the first with the
// zlib header in front, the last with the Adler-32 behind. Each becomes an IDAT chunk of its own (a PNG's
// IDAT chunks may split the stream anywhere), so the stream is never copied whole.
std::vector<Band> compress_rows(const Rows& r, int jobs) {
  const int band_rows = static_cast<int>(std::clamp<std::size_t>(kBandBytes / (r.row_bytes + 1), 1, std::max(r.height, 1)));
  const int count = std::max(1, (r.height + band_rows - 1) / band_rows);
  std::vector<Band> bands(static_cast<std::size_t>(count));
  parallel_for_workers(bands.size(), jobs, [&]() -> std::function<void(std::size_t)> {
    auto compressor = std::make_shared<BandCompressor>();
    return [&, compressor](std::size_t b) {
      const int y0 = static_cast<int>(b) * band_rows;
      bands[b] = compressor->compress(r, y0, std::min(r.height, y0 + band_rows), static_cast<int>(b) == count - 1);
    };
  });
  uLong adler = adler32(0, nullptr, 0);
  for (const Band& b : bands) adler = adler32_combine(adler, b.adler, static_cast<z_off_t>(b.size));
  const std::uint8_t header[2] = {0x78, 0x01};  // deflate, 32 KiB window; "fastest" (FLEVEL 0) and FCHECK
  bands.front().deflated.insert(bands.front().deflated.begin(), header, header + 2);
  for (int shift = 24; shift >= 0; shift -= 8) bands.back().deflated.push_back(static_cast<std::uint8_t>(adler >> shift));
  return bands;
}

// Writes one PNG to f around its compressed rows; returns false when libpng failed (its message is in `why`).
bool write_png_stream(std::FILE* f, int width, int height, int color_type, const std::vector<Band>& compressed, char* why) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, why, png_error_to_buffer, png_warning_ignored);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, color_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  // The rows are already compressed: libpng writes them as IDAT chunks (with their CRCs), then IEND.
  for (const Band& b : compressed) png_write_chunk(png, reinterpret_cast<png_const_bytep>("IDAT"), b.deflated.data(), b.deflated.size());
  png_write_chunk(png, reinterpret_cast<png_const_bytep>("IEND"), nullptr, 0);
  png_destroy_write_struct(&png, &info);
  return !std::ferror(f);
}

int channels_of(int color_type) {
  switch (color_type) {
    case PNG_COLOR_TYPE_GRAY_ALPHA: return 2;
    case PNG_COLOR_TYPE_RGB: return 3;
    case PNG_COLOR_TYPE_RGBA: return 4;
    default: return 1;
  }
}

void write_png_file(const std::string& path, int width, int height, int color_type, const std::uint8_t* pixels, std::size_t stride,
                    int jobs, const std::uint8_t (*levels)[4] = nullptr) {
  const int channels = channels_of(color_type);
  const Rows rows{pixels, stride, static_cast<std::size_t>(width) * channels, height, channels, levels};
  std::vector<Band> compressed;
  try {
    compressed = compress_rows(rows, jobs);
  } catch (const Error& e) {
    throw Error("cannot write '" + path + "': " + e.what());
  }
  if (path == "-" && ::isatty(STDOUT_FILENO)) throw Error("refusing to write a PNG to a terminal: redirect standard output, or name a file");
  write_file_atomically(path, [&](std::FILE* f) {
    char why[kMessageSize] = "write error";
    if (!write_png_stream(f, width, height, color_type, compressed, why))
      throw Error("cannot write '" + path + "': " + (std::ferror(f) ? std::strerror(errno) : why));
  });
}

// The fewest channels that hold every colour exactly: gray when each is gray, alpha only when one is not
// opaque. People load these files into numpy and Pillow, where gray text should read as gray levels.
int color_type_for(bool all_gray, bool all_opaque) {
  if (all_gray) return all_opaque ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_GRAY_ALPHA;
  return all_opaque ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA;
}

// One pixel's bytes in the colour type's channel order.
int pack(Rgba c, int color_type, std::uint8_t* out) {
  switch (color_type) {
    case PNG_COLOR_TYPE_GRAY: out[0] = c.r; return 1;
    case PNG_COLOR_TYPE_GRAY_ALPHA: out[0] = c.r, out[1] = c.a; return 2;
    case PNG_COLOR_TYPE_RGB: out[0] = c.r, out[1] = c.g, out[2] = c.b; return 3;
    default: out[0] = c.r, out[1] = c.g, out[2] = c.b, out[3] = c.a; return 4;
  }
}

bool is_gray(Rgba c) { return c.r == c.g && c.g == c.b; }

}  // namespace

void write_png(const std::string& path, const GrayImage& image, int jobs) {
  write_png_file(path, image.width(), image.height(), PNG_COLOR_TYPE_GRAY, image.pixels().data(),
                 static_cast<std::size_t>(image.width()), jobs);
}

void write_png(const std::string& path, const RgbaImage& image, int jobs) {
  bool all_gray = true, all_opaque = true;
  for (const Rgba& c : image.pixels()) {
    all_gray &= is_gray(c);
    all_opaque &= c.a == 255;
  }
  const int type = color_type_for(all_gray, all_opaque);
  if (type == PNG_COLOR_TYPE_RGBA) {
    write_png_file(path, image.width(), image.height(), type, reinterpret_cast<const std::uint8_t*>(image.pixels().data()),
                   static_cast<std::size_t>(image.width()) * 4, jobs);
    return;
  }
  const int channels = channels_of(type);
  std::vector<std::uint8_t> packed(image.pixels().size() * static_cast<std::size_t>(channels));
  std::uint8_t* out = packed.data();
  for (const Rgba& c : image.pixels()) out += pack(c, type, out);
  write_png_file(path, image.width(), image.height(), type, packed.data(), static_cast<std::size_t>(image.width()) * channels, jobs);
}

namespace {

std::vector<std::uint8_t> encode_png_memory(int width, int height, int color_type, const std::uint8_t* pixels) {
  const int channels = channels_of(color_type);
  const std::size_t stride = static_cast<std::size_t>(width) * channels;
  const std::vector<Band> compressed = compress_rows(Rows{pixels, stride, stride, height, channels, nullptr}, 1);
  char* buffer = nullptr;
  std::size_t size = 0;
  std::FILE* f = ::open_memstream(&buffer, &size);
  if (!f) throw Error(std::string("cannot encode a PNG in memory: ") + std::strerror(errno));
  char why[kMessageSize] = "write error";
  const bool ok = write_png_stream(f, width, height, color_type, compressed, why);
  std::fclose(f);
  std::vector<std::uint8_t> out(buffer, buffer + size);
  std::free(buffer);
  if (!ok) throw Error(std::string("cannot encode a PNG in memory: ") + why);
  return out;
}

}  // namespace

std::vector<std::uint8_t> encode_png(const RgbaImage& image) {
  return encode_png_memory(image.width(), image.height(), PNG_COLOR_TYPE_RGBA, reinterpret_cast<const std::uint8_t*>(image.pixels().data()));
}

std::vector<std::uint8_t> encode_png(const GrayImage& image) {
  return encode_png_memory(image.width(), image.height(), PNG_COLOR_TYPE_GRAY, image.pixels().data());
}

void write_png(const std::string& path, const GrayImage& indices, const std::array<Rgba, 256>& palette, int jobs) {
  bool all_gray = true, all_opaque = true;
  for (const Rgba& c : palette) {
    all_gray &= is_gray(c);
    all_opaque &= c.a == 255;
  }
  const int type = color_type_for(all_gray, all_opaque);
  std::uint8_t levels[256][4];  // each level's pixel bytes
  for (int i = 0; i < 256; ++i) pack(palette[i], type, levels[i]);
  write_png_file(path, indices.width(), indices.height(), type, indices.pixels().data(), static_cast<std::size_t>(indices.width()), jobs,
                 levels);
}

RgbaImage read_png(const std::string& path) {
  const std::vector<std::uint8_t> bytes = read_file(path, "PNG");
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&img, bytes.data(), bytes.size()))
    throw Error("'" + path + "' is not a readable PNG: " + img.message);
  try {
    check_canvas_size(img.width, img.height);
  } catch (const Error& e) {
    png_image_free(&img);
    throw Error("'" + path + "': " + e.what());
  }
  img.format = PNG_FORMAT_RGBA;
  RgbaImage out(static_cast<int>(img.width), static_cast<int>(img.height));
  if (!png_image_finish_read(&img, nullptr, out.pixels().data(), 0, nullptr))
    throw Error("'" + path + "' is not a readable PNG: " + img.message);
  return out;
}

}  // namespace glyphscan

namespace glyphscan {
namespace {

void check_field(int width, int height, std::span<const float> values) {
  check_canvas_size(width, height);
  if (values.size() != static_cast<std::size_t>(width) * height) throw Error("a field of " + std::to_string(values.size()) + " values is not " +
                                                                          std::to_string(width) + "x" + std::to_string(height));
}

// The floats' bytes, little-endian whatever the machine.
void put_floats(std::FILE* f, const float* values, std::size_t n) {
  std::vector<std::uint8_t> bytes(n * 4);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t u;
    std::memcpy(&u, &values[i], 4);
    for (int b = 0; b < 4; ++b) bytes[i * 4 + b] = static_cast<std::uint8_t>(u >> (8 * b));
  }
  std::fwrite(bytes.data(), 1, bytes.size(), f);
}

}  // namespace

std::string png_data_uri(const RgbaImage& image) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const std::vector<std::uint8_t> bytes = encode_png(image);
  std::string out = "data:image/png;base64,";
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t n = std::uint32_t{bytes[i]} << 16 | (i + 1 < bytes.size() ? std::uint32_t{bytes[i + 1]} << 8 : 0) |
                            (i + 2 < bytes.size() ? bytes[i + 2] : 0);
    out += kAlphabet[n >> 18 & 63];
    out += kAlphabet[n >> 12 & 63];
    out += i + 1 < bytes.size() ? kAlphabet[n >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[n & 63] : '=';
  }
  return out;
}

void write_pfm(const std::string& path, int width, int height, std::span<const float> values) {
  check_field(width, height, values);
  write_file_atomically(path, [&](std::FILE* f) {
    std::fprintf(f, "Pf\n%d %d\n-1.0\n", width, height);  // a negative scale: little-endian
    for (int y = height - 1; y >= 0; --y) put_floats(f, values.data() + static_cast<std::size_t>(y) * width, static_cast<std::size_t>(width));
  });
}

void write_npy(const std::string& path, int width, int height, std::span<const float> values) {
  check_field(width, height, values);
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + std::to_string(height) + ", " + std::to_string(width) + "), }";
  // The magic, version 1.0, the header's length, then the header padded with spaces to a multiple of 64.
  const std::size_t total = (10 + header.size() + 1 + 63) / 64 * 64;
  header.append(total - 10 - header.size() - 1, ' ');
  header += '\n';
  write_file_atomically(path, [&](std::FILE* f) {
    const std::uint16_t n = static_cast<std::uint16_t>(header.size());
    const unsigned char magic[10] = {0x93, 'N', 'U', 'M', 'P', 'Y', 1, 0, static_cast<unsigned char>(n & 0xff), static_cast<unsigned char>(n >> 8)};
    std::fwrite(magic, 1, sizeof magic, f);
    std::fwrite(header.data(), 1, header.size(), f);
    put_floats(f, values.data(), values.size());
  });
}

}  // namespace glyphscan
