#include "peers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include FT_OUTLINE_H

#if GLYPHSCAN_PEER_AGG
#include <agg_conv_curve.h>
#include <agg_path_storage.h>
#include <agg_pixfmt_gray.h>
#include <agg_rasterizer_scanline_aa.h>
#include <agg_renderer_base.h>
#include <agg_renderer_scanline.h>
#include <agg_scanline_u.h>
#endif
#if GLYPHSCAN_PEER_CAIRO
#include <cairo.h>
#endif
#if GLYPHSCAN_PEER_STB
#include <stb_truetype.h>
#endif

#if GLYPHSCAN_PEER_AB_GLYPH
extern "C" {
struct glyphscan_ab_peer;
struct PeerSegment {
  std::uint32_t kind;  // 1 line, 2 quadratic, 3 cubic: bench/ab_glyph/lib.rs's Segment
  float p[8];
};
glyphscan_ab_peer* glyphscan_ab_new();
void glyphscan_ab_free(glyphscan_ab_peer*);
void glyphscan_ab_render(glyphscan_ab_peer*, const PeerSegment*, std::size_t, std::size_t, std::size_t, std::uint8_t*);
}
#endif

namespace glyphscan::cli {
namespace {

// FT_Outline_Decompose into a sink, with points moved onto the canvas: 26.6, y down, as integers.
template <class Sink>
void decompose(const FT_Outline& ft, const Placement& place, Sink& sink) {
  struct Context {
    Sink* sink;
    FT_Pos ox, oy;
    FT_Vector at(const FT_Vector* v) const { return {v->x + ox, oy - v->y}; }
  } context{&sink, static_cast<FT_Pos>(place.origin.x64), static_cast<FT_Pos>(place.origin.y64)};
  static const FT_Outline_Funcs funcs = {
      [](const FT_Vector* to, void* c) {
        auto* k = static_cast<Context*>(c);
        k->sink->move(k->at(to));
        return 0;
      },
      [](const FT_Vector* to, void* c) {
        auto* k = static_cast<Context*>(c);
        k->sink->line(k->at(to));
        return 0;
      },
      [](const FT_Vector* control, const FT_Vector* to, void* c) {
        auto* k = static_cast<Context*>(c);
        k->sink->conic(k->at(control), k->at(to));
        return 0;
      },
      [](const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* c) {
        auto* k = static_cast<Context*>(c);
        k->sink->cubic(k->at(c1), k->at(c2), k->at(to));
        return 0;
      },
      0, 0};
  FT_Outline copy = ft;  // FT_Outline_Decompose takes a non-const outline; it does not write to it
  FT_Outline_Decompose(&copy, &funcs, &context);
}

constexpr double px(FT_Pos v) { return static_cast<double>(v) / 64; }

// A peer that renders into a w x h byte buffer of its own, rows packed.
class BufferPeer : public Peer {
 public:
  void result(GrayImage& out) const override {
    out.resize(width_, height_);
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x) out.at(x, y) = buffer_[static_cast<std::size_t>(y) * stride_ + x];
  }

 protected:
  std::uint8_t* size_buffer(int width, int height, int stride) {
    width_ = width;
    height_ = height;
    stride_ = stride;
    const std::size_t bytes = static_cast<std::size_t>(stride) * static_cast<std::size_t>(height);
    if (buffer_.size() < bytes) buffer_.resize(bytes);
    return buffer_.data();
  }
  std::vector<std::uint8_t> buffer_;
  int width_ = 0, height_ = 0, stride_ = 0;
};

#if GLYPHSCAN_PEER_AGG
class AggPeer final : public BufferPeer {
 public:
  const char* name() const override { return "AGG 2.6"; }
  const char* does() const override {
    return "scanline AA (8-bit subpixel cells, accumulated, overlaps counted twice), non-zero; curves by conv_curve's "
           "adaptive subdivision (approximation scale 1); the canvas cleared by renderer_base::clear";
  }
  void render(const FT_Outline& ft, const Placement& place) override {
    std::uint8_t* data = size_buffer(place.width, place.height, place.width);
    agg::rendering_buffer buffer(data, static_cast<unsigned>(place.width), static_cast<unsigned>(place.height), place.width);
    agg::pixfmt_gray8 pixels(buffer);
    agg::renderer_base<agg::pixfmt_gray8> base(pixels);
    base.clear(agg::gray8(0));
    path_.remove_all();
    decompose(ft, place, *this);
    agg::conv_curve<agg::path_storage> curves(path_);
    raster_.reset();
    raster_.filling_rule(agg::fill_non_zero);
    raster_.add_path(curves);
    agg::render_scanlines_aa_solid(raster_, scanline_, base, agg::gray8(255));
  }
  void move(FT_Vector p) { path_.move_to(px(p.x), px(p.y)); }
  void line(FT_Vector p) { path_.line_to(px(p.x), px(p.y)); }
  void conic(FT_Vector c, FT_Vector p) { path_.curve3(px(c.x), px(c.y), px(p.x), px(p.y)); }
  void cubic(FT_Vector c1, FT_Vector c2, FT_Vector p) { path_.curve4(px(c1.x), px(c1.y), px(c2.x), px(c2.y), px(p.x), px(p.y)); }

 private:
  agg::path_storage path_;
  agg::rasterizer_scanline_aa<> raster_;
  agg::scanline_u8 scanline_;
};
#endif

#if GLYPHSCAN_PEER_CAIRO
class CairoPeer final : public BufferPeer {
 public:
  ~CairoPeer() override { release(); }
  const char* name() const override { return "cairo 1.16"; }
  const char* does() const override {
    return "image backend, A8, CAIRO_ANTIALIAS_DEFAULT, non-zero (CAIRO_FILL_RULE_WINDING); curves flattened to "
           "cairo's default tolerance 0.1 px, quadratics given as cubics; the glyph's area cleared (memset) on a reused surface";
  }
  void render(const FT_Outline& ft, const Placement& place) override {
    if (!cr_ || place.width > surface_width_ || place.height > surface_height_) {
      release();
      surface_width_ = std::max(place.width, surface_width_);
      surface_height_ = std::max(place.height, surface_height_);
      const int big_stride = cairo_format_stride_for_width(CAIRO_FORMAT_A8, surface_width_);
      std::uint8_t* data = size_buffer(surface_width_, surface_height_, big_stride);
      surface_ = cairo_image_surface_create_for_data(data, CAIRO_FORMAT_A8, surface_width_, surface_height_, big_stride);
      cr_ = cairo_create(surface_);
      cairo_set_fill_rule(cr_, CAIRO_FILL_RULE_WINDING);
    }
    // The glyph goes in the surface's top-left corner; only that area is cleared.
    width_ = place.width;
    height_ = place.height;
    for (int y = 0; y < place.height; ++y) std::memset(buffer_.data() + static_cast<std::size_t>(y) * stride_, 0, static_cast<std::size_t>(place.width));
    cairo_surface_mark_dirty_rectangle(surface_, 0, 0, place.width, place.height);
    cairo_new_path(cr_);
    decompose(ft, place, *this);
    cairo_fill(cr_);
    cairo_surface_flush(surface_);
  }
  void move(FT_Vector p) { cairo_move_to(cr_, at_x_ = px(p.x), at_y_ = px(p.y)); }
  void line(FT_Vector p) { cairo_line_to(cr_, at_x_ = px(p.x), at_y_ = px(p.y)); }
  void conic(FT_Vector c, FT_Vector p) {  // the quadratic as the cubic it is: controls 2/3 of the way to c
    const double cx = px(c.x), cy = px(c.y), x = px(p.x), y = px(p.y);
    cairo_curve_to(cr_, at_x_ + 2 * (cx - at_x_) / 3, at_y_ + 2 * (cy - at_y_) / 3, x + 2 * (cx - x) / 3, y + 2 * (cy - y) / 3, x, y);
    at_x_ = x;
    at_y_ = y;
  }
  void cubic(FT_Vector c1, FT_Vector c2, FT_Vector p) {
    cairo_curve_to(cr_, px(c1.x), px(c1.y), px(c2.x), px(c2.y), at_x_ = px(p.x), at_y_ = px(p.y));
  }

 private:
  void release() {
    if (cr_) cairo_destroy(cr_);
    if (surface_) cairo_surface_destroy(surface_);
    cr_ = nullptr;
    surface_ = nullptr;
  }
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
  int surface_width_ = 0, surface_height_ = 0;
  double at_x_ = 0, at_y_ = 0;
};
#endif

#if GLYPHSCAN_PEER_STB
class StbPeer final : public BufferPeer {
 public:
  const char* name() const override { return "stb_truetype 1.26"; }
  const char* does() const override {
    return "v2 rasterizer (signed area accumulated, overlaps counted twice, absolute value), non-zero; curves "
           "flattened to 0.35 px as stbtt_GetGlyphBitmap does; writes every pixel; allocates its edges per glyph";
  }
  void render(const FT_Outline& ft, const Placement& place) override {
    // stb's vertices are 16-bit: 1/64 px where the glyph fits, coarser where it does not.
    FT_Pos largest = 1;
    for (int i = 0; i < ft.n_points; ++i)
      largest = std::max({largest, std::abs(ft.points[i].x + static_cast<FT_Pos>(place.origin.x64)),
                          std::abs(static_cast<FT_Pos>(place.origin.y64) - ft.points[i].y)});
    shift_ = 0;
    while ((largest >> shift_) > 32000) ++shift_;
    vertices_.clear();
    decompose(ft, place, *this);
    std::uint8_t* data = size_buffer(place.width, place.height, place.width);
    stbtt__bitmap bitmap{place.width, place.height, place.width, data};
    const float scale = static_cast<float>(1 << shift_) / 64;
    stbtt_Rasterize(&bitmap, 0.35f, vertices_.data(), static_cast<int>(vertices_.size()), scale, scale, 0, 0, 0, 0, 0, nullptr);
  }
  void move(FT_Vector p) { add(STBTT_vmove, p); }
  void line(FT_Vector p) { add(STBTT_vline, p); }
  void conic(FT_Vector c, FT_Vector p) { add(STBTT_vcurve, p, c); }
  void cubic(FT_Vector c1, FT_Vector c2, FT_Vector p) { add(STBTT_vcubic, p, c1, c2); }

 private:
  void add(unsigned char type, FT_Vector p, FT_Vector c = {}, FT_Vector c1 = {}) {
    auto s = [&](FT_Pos v) { return static_cast<stbtt_vertex_type>(v >> shift_); };
    stbtt_vertex v{};
    v.type = type;
    v.x = s(p.x);
    v.y = s(p.y);
    v.cx = s(c.x);
    v.cy = s(c.y);
    v.cx1 = s(c1.x);
    v.cy1 = s(c1.y);
    vertices_.push_back(v);
  }
  std::vector<stbtt_vertex> vertices_;
  int shift_ = 0;
};
#endif

#if GLYPHSCAN_PEER_AB_GLYPH
class AbGlyphPeer final : public BufferPeer {
 public:
  AbGlyphPeer() : peer_(glyphscan_ab_new()) {}
  ~AbGlyphPeer() override { glyphscan_ab_free(peer_); }
  AbGlyphPeer(const AbGlyphPeer&) = delete;
  AbGlyphPeer& operator=(const AbGlyphPeer&) = delete;
  const char* name() const override { return "ab_glyph_rasterizer 0.1.7"; }
  const char* does() const override {
    return "font-rs' dense f32 accumulation (overlaps counted twice, absolute value), non-zero; curves cut into "
           "lines by its own fixed rule; one call per glyph through C, which resets (clears) its buffer";
  }
  void render(const FT_Outline& ft, const Placement& place) override {
    segments_.clear();
    decompose(ft, place, *this);
    std::uint8_t* data = size_buffer(place.width, place.height, place.width);
    glyphscan_ab_render(peer_, segments_.data(), segments_.size(), static_cast<std::size_t>(place.width),
                        static_cast<std::size_t>(place.height), data);
  }
  void move(FT_Vector p) { at_ = p; }
  void line(FT_Vector p) { add(1, {at_, p}); }
  void conic(FT_Vector c, FT_Vector p) { add(2, {at_, c, p}); }
  void cubic(FT_Vector c1, FT_Vector c2, FT_Vector p) { add(3, {at_, c1, c2, p}); }

 private:
  void add(std::uint32_t kind, std::initializer_list<FT_Vector> points) {
    PeerSegment s{kind, {}};
    int k = 0;
    for (const FT_Vector& v : points) {
      s.p[k++] = static_cast<float>(px(v.x));
      s.p[k++] = static_cast<float>(px(v.y));
    }
    segments_.push_back(s);
    at_ = *(points.end() - 1);
  }
  glyphscan_ab_peer* peer_;
  std::vector<PeerSegment> segments_;
  FT_Vector at_{};
};
#endif

}  // namespace

std::vector<std::unique_ptr<Peer>> make_peers() {
  std::vector<std::unique_ptr<Peer>> peers;
#if GLYPHSCAN_PEER_AB_GLYPH
  peers.push_back(std::make_unique<AbGlyphPeer>());
#endif
#if GLYPHSCAN_PEER_STB
  peers.push_back(std::make_unique<StbPeer>());
#endif
#if GLYPHSCAN_PEER_AGG
  peers.push_back(std::make_unique<AggPeer>());
#endif
#if GLYPHSCAN_PEER_CAIRO
  peers.push_back(std::make_unique<CairoPeer>());
#endif
  return peers;
}

std::vector<MissingPeer> missing_peers() {
  std::vector<MissingPeer> missing;
  const char* why = " was not found when glyphscan was configured";
  if (!GLYPHSCAN_PEER_AB_GLYPH)
    missing.push_back({"ab_glyph_rasterizer", std::string("cargo with librust-ab-glyph-rasterizer-dev") + why});
  if (!GLYPHSCAN_PEER_STB) missing.push_back({"stb_truetype", std::string("libstb-dev") + why});
  if (!GLYPHSCAN_PEER_AGG) missing.push_back({"AGG", std::string("libagg-dev") + why});
  if (!GLYPHSCAN_PEER_CAIRO) missing.push_back({"cairo", std::string("libcairo2-dev") + why});
  return missing;
}

}  // namespace glyphscan::cli
