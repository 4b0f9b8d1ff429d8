#include "glyphscan/font/draw.hpp"
#include "glyphscan/font/freetype.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include "glyphscan/font/file_io.hpp"
#include "glyphscan/font/font.hpp"
#include "glyphscan/font/png.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/raster.hpp"
#include "glyphscan/raster/utf8.hpp"

namespace glyphscan {

namespace {

constexpr int kMinCircleSides = 8;
constexpr int kMaxCircleSides = 2048;  // keeps the tolerance up to a radius of about 20000 px

// A regular n-gon inscribed in a circle of radius r stays within r (1 - cos(pi / n)) of it.
int circle_sides(double radius) {
  if (radius <= kDrawTolerancePx) return kMinCircleSides;
  const double n = std::numbers::pi / std::acos(1 - kDrawTolerancePx / radius);
  return std::clamp(static_cast<int>(std::ceil(n)), kMinCircleSides, kMaxCircleSides);
}

// Dash pattern of a stroke of the given width (the same in PNG and SVG).
double dash_on(double width) { return 4 * width + 2; }
double dash_off(double width) { return 3 * width + 2; }

void push_polygon(Polygons& out, const std::vector<Vec2>& poly) {
  out.points.insert(out.points.end(), poly.begin(), poly.end());
  out.ends.push_back(static_cast<std::uint32_t>(out.points.size()));
}

}  // namespace

std::vector<Vec2> circle_polygon(Vec2 c, double r) {
  const int n = circle_sides(r);
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    p.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});  // the way the capsules turn, for paint_union
  }
  return p;
}

Polygons stroke_polyline(const std::vector<Vec2>& points, double width, bool closed) {
  Polygons out;
  const double r = width / 2;
  const std::size_t n = points.size();
  if (n == 0 || !(r > 0)) return out;
  if (n == 1) {
    push_polygon(out, circle_polygon(points[0], r));
    return out;
  }
  const std::size_t segments = closed ? n : n - 1;
  const int half = std::max(4, circle_sides(r) / 2);
  for (std::size_t i = 0; i < segments; ++i) {
    const Vec2 a = points[i], b = points[(i + 1) % n];
    const double len = distance(a, b);
    if (len == 0) {
      push_polygon(out, circle_polygon(a, r));
      continue;
    }
    const double angle = std::atan2(b.y - a.y, b.x - a.x);
    std::vector<Vec2> capsule;
    // Half-disc around b from angle - 90 to angle + 90 degrees, then around a from angle + 90 to angle + 270.
    for (int k = 0; k <= half; ++k) {
      const double t = angle - std::numbers::pi / 2 + std::numbers::pi * k / half;
      capsule.push_back({b.x + r * std::cos(t), b.y + r * std::sin(t)});
    }
    for (int k = 0; k <= half; ++k) {
      const double t = angle + std::numbers::pi / 2 + std::numbers::pi * k / half;
      capsule.push_back({a.x + r * std::cos(t), a.y + r * std::sin(t)});
    }
    push_polygon(out, capsule);
  }
  return out;
}

std::vector<std::vector<Vec2>> dash_polyline(const std::vector<Vec2>& points, double on, double off) {
  std::vector<std::vector<Vec2>> dashes;
  if (points.size() < 2 || !(on > 0) || !(off >= 0)) return dashes;
  bool drawing = true;
  double left = on;
  std::vector<Vec2> current{points[0]};
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    Vec2 a = points[i];
    const Vec2 b = points[i + 1];
    double len = distance(a, b);
    while (len > left) {
      const Vec2 cut = lerp(a, b, left / len);
      if (drawing) {
        current.push_back(cut);
        dashes.push_back(std::move(current));
        current.clear();
      } else {
        current = {cut};
      }
      len -= left;
      a = cut;
      drawing = !drawing;
      left = drawing ? on : off;
    }
    left -= len;
    if (drawing) current.push_back(b);
  }
  if (drawing && current.size() >= 2) dashes.push_back(std::move(current));
  return dashes;
}

Scene::Scene(int width, int height, Rgba background) : width_(width), height_(height), background_(background) {
  check_canvas_size(width, height);
}

void Scene::stroke(std::vector<Vec2> points, double width, Rgba color, bool closed, bool dashed) {
  Item& i = items_.emplace_back();
  i.kind = Item::Kind::Stroke;
  i.points = std::move(points);
  i.size = width;
  i.color = color;
  i.closed = closed;
  i.dashed = dashed;
}

void Scene::fill(Outline outline, Rgba color) {
  Item& i = items_.emplace_back();
  i.kind = Item::Kind::Fill;
  i.outline = std::move(outline);
  i.color = color;
}

void Scene::dot(Vec2 c, double r, Rgba fill, Rgba ring, double ring_width) {
  Item& i = items_.emplace_back();
  i.kind = Item::Kind::Dot;
  i.at = c;
  i.size = r;
  i.color = fill;
  i.ring = ring;
  i.ring_width = ring_width;
}

void Scene::label(Vec2 at, std::string text, double size, Rgba color) {
  Item& i = items_.emplace_back();
  i.kind = Item::Kind::Label;
  i.at = at;
  i.text = std::move(text);
  i.size = size;
  i.color = color;
}

void Scene::image(int left, int top, RgbaImage pixels) {
  Item& i = items_.emplace_back();
  i.kind = Item::Kind::Image;
  i.at = {double(left), double(top)};
  i.pixels = std::move(pixels);
}

namespace {

// Paints coverage masks onto the image: straight-alpha source-over in sRGB values.
class Painter {
 public:
  Painter(RgbaImage& image) : image_(image), mask_(image.width(), image.height()) {}

  // The union of the polygons, painted once in `color`: overlapping pieces of one stroke do not darken each
  // other. The filler's coverage is the exact area of the non-zero union (all pieces turn the same way), in
  // time that grows with the edges, not with the pieces' boxes (3000 long diagonal strokes took minutes).
  void paint_union(const Polygons& pieces, Rgba color) { paint_fill(pieces, FillRule::NonZero, color); }

  void paint_fill(const Polygons& polys, FillRule rule, Rgba color) {
    raster_.fill(polys, rule, mask_);
    composite(bounds_of(polys.points), color);
  }

  // A straight-alpha picture over the image, source-over, at whole pixels.
  void paint_image(int left, int top, const RgbaImage& pixels) {
    for (int y = 0; y < pixels.height(); ++y)
      for (int x = 0; x < pixels.width(); ++x) {
        const int cx = left + x, cy = top + y;
        if (cx < 0 || cy < 0 || cx >= image_.width() || cy >= image_.height()) continue;
        const Rgba c = pixels.at(x, y);
        if (c.a) blend(image_.at(cx, cy), c, c.a / 255.0);
      }
  }

 private:
  template <class F>
  void for_box(const Rect& b, F f) {
    if (b.empty()) return;
    const int x0 = std::max(0, static_cast<int>(std::floor(b.x0))), x1 = std::min(image_.width(), static_cast<int>(std::ceil(b.x1)));
    const int y0 = std::max(0, static_cast<int>(std::floor(b.y0))), y1 = std::min(image_.height(), static_cast<int>(std::ceil(b.y1)));
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) f(x, y);
  }

  // Source-over of colour c at alpha a onto d, straight alpha.
  static void blend(Rgba& d, Rgba c, double a) {
    const double da = d.a / 255.0, oa = a + da * (1 - a);
    auto mix = [&](std::uint8_t s, std::uint8_t t) {
      return static_cast<std::uint8_t>(std::lround(oa > 0 ? (s * a + t * da * (1 - a)) / oa : 0));
    };
    d = {mix(c.r, d.r), mix(c.g, d.g), mix(c.b, d.b), static_cast<std::uint8_t>(std::lround(oa * 255))};
  }

  void composite(const Rect& box, Rgba c) {
    for_box(box, [&](int x, int y) {
      const int cov = mask_.at(x, y);
      mask_.at(x, y) = 0;
      if (cov == 0) return;
      blend(image_.at(x, y), c, cov / 255.0 * c.a / 255.0);
    });
  }

  RgbaImage& image_;
  GrayImage mask_;
  Rasterizer raster_;
};

}  // namespace

double label_width(const std::string& text, double size_px) {
  thread_local std::optional<Font> font;
  if (!font) font = Font::open_default();
  font->set_pixel_size(size_px);
  double width = 0;
  for (char32_t c : decode_utf8(text).text) {
    font->load_outline(font->glyph_index(c));
    width += font->loaded_metrics().advance_px;
  }
  return width;
}

RgbaImage Scene::render() const {
  RgbaImage image(width_, height_, background_);
  Painter painter(image);
  Polygons polys;
  std::optional<Font> font;  // the bundled font, opened on the first label
  for (const Item& item : items_) {
    switch (item.kind) {
      case Item::Kind::Stroke: {
        if (!item.dashed) {
          painter.paint_union(stroke_polyline(item.points, item.size, item.closed), item.color);
          break;
        }
        std::vector<Vec2> path = item.points;
        if (item.closed && !path.empty()) path.push_back(path.front());
        Polygons all;
        for (const auto& dash : dash_polyline(path, dash_on(item.size), dash_off(item.size))) {
          const Polygons p = stroke_polyline(dash, item.size, false);
          for (std::size_t i = 0; i < p.count(); ++i) push_polygon(all, std::vector<Vec2>(p.polygon(i).begin(), p.polygon(i).end()));
        }
        painter.paint_union(all, item.color);
        break;
      }
      case Item::Kind::Fill:
        flatten(item.outline, kDrawTolerancePx, polys);
        painter.paint_fill(polys, item.outline.fill_rule, item.color);
        break;
      case Item::Kind::Dot:
        polys.clear();
        push_polygon(polys, circle_polygon(item.at, item.size));
        if (item.color.a) painter.paint_fill(polys, FillRule::NonZero, item.color);
        if (item.ring_width > 0 && item.ring.a)
          painter.paint_union(stroke_polyline(circle_polygon(item.at, item.size), item.ring_width, true), item.ring);
        break;
      case Item::Kind::Image:
        painter.paint_image(static_cast<int>(item.at.x), static_cast<int>(item.at.y), item.pixels);
        break;
      case Item::Kind::Label: {
        if (!font) font = Font::open_default();
        font->set_pixel_size(item.size);
        Vec2 pen = item.at;
        Outline glyph;
        for (char32_t c : decode_utf8(item.text).text) {
          FT_Outline& ft = font->load_outline(font->glyph_index(c));
          convert_outline(ft, Placement{width_, height_, GlyphOrigin::from_pixels(pen)}, glyph);
          flatten(glyph, kDrawTolerancePx, polys);
          painter.paint_fill(polys, glyph.fill_rule, item.color);
          pen.x += font->loaded_metrics().advance_px;
        }
        break;
      }
    }
  }
  return image;
}

namespace {

std::string svg_color(Rgba c) {
  char b[64];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", c.r, c.g, c.b);
  return b;
}
std::string svg_opacity(Rgba c) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", c.a / 255.0);
  return b;
}
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  std::string s = b;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}
std::string pt(Vec2 p) { return num(p.x) + "," + num(p.y); }

// Text for an SVG: well-formed XML 1.0 for any bytes. Invalid UTF-8, and the characters XML does not allow
// (C0 controls but tab, line feed and carriage return; U+FFFE, U+FFFF), become U+FFFD.
std::string xml_escape(const std::string& s) {
  std::string out;
  for (const char32_t c : decode_utf8(s).text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0xFFFE || c == 0xFFFF) out += encode_utf8(0xFFFD);
    else out += encode_utf8(c);
  }
  return out;
}

}  // namespace

std::string Scene::svg(std::size_t max_bytes) const {
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width_) + "\" height=\"" +
                  std::to_string(height_) + "\" viewBox=\"0 0 " + std::to_string(width_) + " " + std::to_string(height_) + "\">\n";
  if (background_.a)
    s += "<rect width=\"100%\" height=\"100%\" fill=\"" + svg_color(background_) + "\" fill-opacity=\"" + svg_opacity(background_) + "\"/>\n";
  for (const Item& item : items_) {
    if (s.size() > max_bytes)
      throw Error("the SVG would be larger than " + std::to_string(max_bytes >> 20) + " MiB; draw less text or write a PNG");
    switch (item.kind) {
      case Item::Kind::Stroke: {
        s += item.closed ? "<polygon" : "<polyline";
        s += " fill=\"none\" stroke=\"" + svg_color(item.color) + "\" stroke-opacity=\"" + svg_opacity(item.color);
        s += "\" stroke-width=\"" + num(item.size) + "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"";
        if (item.dashed) s += " stroke-dasharray=\"" + num(dash_on(item.size)) + " " + num(dash_off(item.size)) + "\"";
        s += " points=\"";
        for (std::size_t i = 0; i < item.points.size(); ++i) {
          if (i) s += ' ';
          s += pt(item.points[i]);
        }
        s += "\"/>\n";
        break;
      }
      case Item::Kind::Fill: {
        std::string d;
        const Outline& o = item.outline;
        for (std::size_t c = 0; c < o.contour_count(); ++c) {
          d.append(1, 'M').append(pt(o.contour_start(c)));
          for (const Segment& seg : o.contour(c)) {
            static constexpr const char* kCommand[] = {"", " L", " Q", " C"};
            d.append(kCommand[seg.degree()]);
            for (int k = 1; k <= seg.degree(); ++k) d.append(k > 1 ? " " : "").append(pt(seg.p[k]));
          }
          d.append(1, 'Z');
        }
        s += "<path fill=\"" + svg_color(item.color) + "\" fill-opacity=\"" + svg_opacity(item.color) + "\" fill-rule=\"";
        s += o.fill_rule == FillRule::EvenOdd ? "evenodd" : "nonzero";
        s += "\" d=\"" + d + "\"/>\n";
        break;
      }
      case Item::Kind::Dot: {
        s += "<circle cx=\"" + num(item.at.x) + "\" cy=\"" + num(item.at.y) + "\" r=\"" + num(item.size) + "\" fill=\"";
        s += item.color.a ? svg_color(item.color) : "none";
        s += "\" fill-opacity=\"" + svg_opacity(item.color) + "\"";
        if (item.ring_width > 0 && item.ring.a)
          s += " stroke=\"" + svg_color(item.ring) + "\" stroke-opacity=\"" + svg_opacity(item.ring) + "\" stroke-width=\"" +
               num(item.ring_width) + "\"";
        s += "/>\n";
        break;
      }
      case Item::Kind::Image:
        s += "<image x=\"" + num(item.at.x) + "\" y=\"" + num(item.at.y) + "\" width=\"" + std::to_string(item.pixels.width()) +
             "\" height=\"" + std::to_string(item.pixels.height()) + "\" href=\"" + png_data_uri(item.pixels) + "\"/>\n";
        break;
      case Item::Kind::Label:
        s += "<text x=\"" + num(item.at.x) + "\" y=\"" + num(item.at.y) + "\" font-family=\"DejaVu Sans\" font-size=\"" +
             num(item.size) + "\" fill=\"" + svg_color(item.color) + "\" fill-opacity=\"" + svg_opacity(item.color) + "\">" +
             xml_escape(item.text) + "</text>\n";
        break;
    }
  }
  return s + "</svg>\n";
}

void Scene::write(const std::string& path, bool as_svg) const {
  if (as_svg)
    write_text_file(path, svg());
  else
    write_png(path, render());
}

}  // namespace glyphscan
