#include "glyphscan/font/freetype.hpp"
#include "glyphscan/tools/inspect.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "glyphscan/font/json.hpp"
#include "glyphscan/raster/bezier.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/flatten.hpp"
#include "glyphscan/raster/utf8.hpp"

namespace glyphscan {

double signed_area(std::span<const Segment> contour) {
  // Area = 1/2 closed integral of (x dy - y dx); per segment a polynomial of degree <= 5 in t, so
  // 3-point Gauss-Legendre on [0, 1] is exact. Closing chords are included (contours are closed).
  static const double kNodes[3] = {0.5 - 0.5 * std::sqrt(0.6), 0.5, 0.5 + 0.5 * std::sqrt(0.6)};
  static const double kWeights[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
  double a = 0;
  auto add = [&](const Bezier& b) {
    const Bezier d = derivative(b);
    for (int k = 0; k < 3; ++k) {
      const Vec2 p = eval(b, kNodes[k]), v = eval(d, kNodes[k]);
      a += kWeights[k] * cross(p, v);
    }
  };
  for (const Segment& s : contour) {
    Bezier b;
    for (int k = 0; k <= s.degree(); ++k) b.points.push_back(s.p[k]);
    add(b);
  }
  if (!contour.empty() && !(contour.back().end() == contour.front().start()))
    add(Bezier{{contour.back().end(), contour.front().start()}});
  return a / 2;
}

namespace {

const char* tag_name(char tag) {
  switch (FT_CURVE_TAG(tag)) {
    case FT_CURVE_TAG_ON: return "on";
    case FT_CURVE_TAG_CONIC: return "conic";
    default: return "cubic";
  }
}

const char* kind_name(SegmentKind k) { return k == SegmentKind::Line ? "line" : k == SegmentKind::Quad ? "quad" : "cubic"; }

std::string unicode_label(std::optional<char32_t> u) {
  if (!u) return "none";
  return codepoint_label(*u);
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

std::vector<ContourInfo> contours_of(FT_Outline& raw) {
  std::vector<ContourInfo> contours;
  // The converter's implied on-curve points are integer halves (FreeType's, in 26.6); in font units that
  // would truncate 847.5 to 847. Converted at twice the coordinates, every midpoint is exact, and halving
  // it back is too. Font units are far below the range where doubling could overflow.
  std::vector<FT_Vector> doubled(raw.points, raw.points + std::max<short>(raw.n_points, 0));
  for (FT_Vector& p : doubled) p = {p.x * 2, p.y * 2};
  FT_Outline twice = raw;
  twice.points = doubled.data();
  Outline converted;
  convert_outline(twice, Placement{}, converted);  // x / 64, -y / 64 in a frame with no offset: undone below
  auto up = [](Vec2 p) { return Vec2{p.x * 32, -p.y * 32}; };
  int start = 0;
  for (int c = 0; c < raw.n_contours; ++c) {
    ContourInfo ci;
    for (int i = start; i <= raw.contours[c]; ++i)
      ci.points.push_back({i, static_cast<long>(raw.points[i].x), static_cast<long>(raw.points[i].y), {}, tag_name(raw.tags[i])});
    start = raw.contours[c] + 1;
    for (std::size_t i = 0; i < ci.points.size(); ++i) {
      const RawPoint& a = ci.points[i];
      const RawPoint& b = ci.points[(i + 1) % ci.points.size()];
      if (a.tag == "conic" && b.tag == "conic") ci.implied.push_back({(a.x + b.x) / 2.0, (a.y + b.y) / 2.0});
    }
    if (static_cast<std::size_t>(c) < converted.contour_count()) {
      for (Segment s : converted.contour(c)) {
        for (int k = 0; k <= s.degree(); ++k) s.p[k] = up(s.p[k]);
        ci.segments.push_back(s);
      }
      ci.signed_area = signed_area(ci.segments);
    }
    contours.push_back(std::move(ci));
  }
  return contours;
}

GlyphInfo inspect_glyph(Font& font, unsigned glyph, double px, Hinting hinting, double tolerance_px) {
  GlyphInfo info;
  info.font = font.name();
  info.format = font.format();
  info.glyph = glyph;
  info.name = font.glyph_name(glyph);
  info.unicode = font.unicode_of(glyph);
  info.px = px;
  info.hinted = hinting != Hinting::None;
  info.tolerance_px = tolerance_px;
  const FaceMetrics fm = font.metrics();
  info.units_per_em = fm.units_per_em;
  info.ascender = fm.ascender;
  info.descender = fm.descender;
  info.components = font.components(glyph);
  if (font.has_color()) {
    info.color_layers = color_layers(font, glyph, 0);
    info.color = has_color_glyph(font, glyph);
  }

  FT_Outline& raw = font.load_unscaled(glyph);
  std::tie(info.advance, info.lsb) = font.unscaled_advance_lsb();
  FT_BBox cbox;
  FT_Outline_Get_CBox(&raw, &cbox);
  if (raw.n_points > 0) info.bbox = Rect{double(cbox.xMin), double(cbox.yMin), double(cbox.xMax), double(cbox.yMax)};
  info.contours = contours_of(raw);
  const int raw_points = raw.n_points;

  // Pixels at the inspected size (hinted when asked): the same points, scaled.
  font.set_pixel_size(px);
  FT_Outline& scaled = font.load_outline(glyph, hinting);
  const GlyphMetrics gm = font.loaded_metrics();
  info.advance_px = gm.advance_px;
  info.bbox_px = gm.bbox_px;
  const bool same_points = scaled.n_points == raw_points;
  const double scale = px / std::max(1, info.units_per_em);
  Outline pixels;
  convert_outline(scaled, Placement{}, pixels);

  Polygons poly;
  for (std::size_t c = 0; c < info.contours.size(); ++c) {
    ContourInfo& ci = info.contours[c];
    for (RawPoint& p : ci.points)
      p.px = same_points ? Vec2{scaled.points[p.index].x / 64.0, -scaled.points[p.index].y / 64.0} : Vec2{p.x * scale, -p.y * scale};
    if (c < pixels.contour_count()) {
      Outline one;
      one.move_to(pixels.contour_start(c));
      for (const Segment& s : pixels.contour(c)) {
        if (s.kind == SegmentKind::Line) one.line_to(s.p[1]);
        if (s.kind == SegmentKind::Quad) one.quad_to(s.p[1], s.p[2]);
        if (s.kind == SegmentKind::Cubic) one.cubic_to(s.p[1], s.p[2], s.p[3]);
      }
      flatten(one, tolerance_px, poly);
      ci.polyline_vertices = static_cast<int>(poly.points.size());
    }
  }
  return info;
}

namespace {

std::string hex_color(Rgba c) {
  char hex[16];
  std::snprintf(hex, sizeof hex, "#%02x%02x%02x%02x", c.r, c.g, c.b, c.a);
  return hex;
}

}  // namespace

std::string inspect_text(const GlyphInfo& g) {
  std::string s;
  s += "font: " + printable(g.font) + " (" + g.format + ")\n";
  s += "glyph " + std::to_string(g.glyph) + (g.name.empty() ? "" : " '" + printable(g.name) + "'") + ", " + unicode_label(g.unicode);
  if (g.unicode) s += " '" + encode_utf8(*g.unicode) + "'";
  s += ", " + exact_number(g.px) + " px, " + (g.hinted ? "hinted" : "unhinted") + "\n";
  s += "metrics (font units, " + std::to_string(g.units_per_em) + " per em): advance " + exact_number(g.advance) + ", lsb " +
       exact_number(g.lsb) + ", ascender " + exact_number(g.ascender) + ", descender " + exact_number(g.descender);
  if (!g.bbox.empty())
    s += ", bbox (" + exact_number(g.bbox.x0) + ", " + exact_number(g.bbox.y0) + ")-(" + exact_number(g.bbox.x1) + ", " + exact_number(g.bbox.y1) + ")";
  s += "\nmetrics (px, y down from the pen): advance " + fmt("%.3f", g.advance_px);
  if (!g.bbox_px.empty())
    s += ", bbox (" + fmt("%.3f", g.bbox_px.x0) + ", " + fmt("%.3f", g.bbox_px.y0) + ")-(" + fmt("%.3f", g.bbox_px.x1) + ", " +
         fmt("%.3f", g.bbox_px.y1) + ")";
  s += "\n";
  if (!g.components.empty()) {
    s += "composite of glyphs:";
    for (unsigned c : g.components) s += " " + std::to_string(c);
    s += "\n";
  }
  if (g.color && g.color_layers.empty()) s += "colour form: a COLR v1 paint graph or a colour bitmap (glyph --color draws it)\n";
  for (std::size_t i = 0; i < g.color_layers.size(); ++i) {
    const ColorLayer& l = g.color_layers[i];
    s += "colour layer " + std::to_string(i) + ": glyph " + std::to_string(l.glyph) + ", ";
    s += l.color ? "palette entry " + std::to_string(l.palette_index) + " " + hex_color(*l.color) : std::string("the foreground (0xFFFF)");
    s += "\n";
  }
  if (g.contours.empty()) s += "no contours (an empty glyph)\n";
  for (std::size_t c = 0; c < g.contours.size(); ++c) {
    const ContourInfo& ci = g.contours[c];
    int lines = 0, quads = 0, cubics = 0;
    for (const Segment& seg : ci.segments) (seg.kind == SegmentKind::Line ? lines : seg.kind == SegmentKind::Quad ? quads : cubics)++;
    s += "contour " + std::to_string(c) + ": " + std::to_string(ci.points.size()) + " points, " +
         (ci.signed_area < 0 ? "clockwise" : "counter-clockwise") + ", area " + fmt("%.1f", ci.signed_area) + " units^2, " +
         std::to_string(ci.segments.size()) + " segments (" + std::to_string(lines) + " line, " + std::to_string(quads) + " quad, " +
         std::to_string(cubics) + " cubic), " + std::to_string(ci.polyline_vertices) + " polyline vertices at " +
         exact_number(g.tolerance_px) + " px\n";
    for (const RawPoint& p : ci.points) {
      char line[160];
      std::snprintf(line, sizeof line, "  point %4d %-5s (%6ld, %6ld)  px (%8.3f, %8.3f)\n", p.index, p.tag.c_str(), p.x, p.y,
                    p.px.x, p.px.y);
      s += line;
    }
    for (Vec2 q : ci.implied) s += "  implied on-curve (" + exact_number(q.x) + ", " + exact_number(q.y) + ")\n";
    for (const Segment& seg : ci.segments) {
      s += std::string("  ") + kind_name(seg.kind);
      for (int k = 0; k <= seg.degree(); ++k) s += " (" + exact_number(seg.p[k].x) + ", " + exact_number(seg.p[k].y) + ")";
      s += "\n";
    }
  }
  return s;
}

std::string inspect_json(const GlyphInfo& g) {
  JsonWriter j;
  j.begin_object();
  j.field("font", g.font).field("format", g.format).field("glyph", g.glyph).field("name", g.name);
  j.key("unicode");
  if (g.unicode)
    j.value(unicode_label(g.unicode));
  else
    j.null();
  j.field("px", g.px).field("hinted", g.hinted).field("units_per_em", g.units_per_em);
  j.key("metrics").begin_object();
  j.field("advance", g.advance).field("lsb", g.lsb).field("ascender", g.ascender).field("descender", g.descender);
  auto rect = [&](const char* name, const Rect& r) {
    j.key(name);
    if (r.empty()) {
      j.null();
      return;
    }
    j.begin_array().value(r.x0).value(r.y0).value(r.x1).value(r.y1).end_array();
  };
  rect("bbox", g.bbox);
  j.field("advance_px", g.advance_px);
  rect("bbox_px", g.bbox_px);
  j.end_object();
  j.key("components").begin_array();
  for (unsigned c : g.components) j.value(c);
  j.end_array();
  j.field("color", g.color);
  j.key("color_layers").begin_array();
  for (const ColorLayer& l : g.color_layers) {
    j.begin_object().field("glyph", l.glyph).field("palette_index", l.palette_index);
    j.field("color", l.color ? hex_color(*l.color) : std::string("foreground"));
    j.end_object();
  }
  j.end_array();
  j.key("contours").begin_array();
  for (const ContourInfo& ci : g.contours) {
    j.begin_object();
    j.key("points").begin_array();
    for (const RawPoint& p : ci.points) {
      j.begin_object();
      j.field("index", p.index).field("x", static_cast<std::int64_t>(p.x)).field("y", static_cast<std::int64_t>(p.y));
      j.field("tag", p.tag).field("px", p.px.x).field("py", p.px.y);
      j.end_object();
    }
    j.end_array();
    j.key("implied").begin_array();
    for (Vec2 q : ci.implied) j.begin_array().value(q.x).value(q.y).end_array();
    j.end_array();
    j.key("segments").begin_array();
    for (const Segment& seg : ci.segments) {
      j.begin_object().field("kind", kind_name(seg.kind)).key("points").begin_array();
      for (int k = 0; k <= seg.degree(); ++k) j.begin_array().value(seg.p[k].x).value(seg.p[k].y).end_array();
      j.end_array().end_object();
    }
    j.end_array();
    j.field("direction", ci.signed_area < 0 ? "clockwise" : "counter-clockwise");
    j.field("signed_area", ci.signed_area).field("polyline_vertices", ci.polyline_vertices);
    j.end_object();
  }
  j.end_array();
  j.end_object();
  return j.str();
}

Scene draw_glyph(const Font& font, const GlyphInfo& g, const std::set<std::string>& layers, double zoom) {
  (void)font;
  constexpr double kMargin = 50;
  const double scale = g.px / std::max(1, g.units_per_em);
  // View box in glyph pixels (y down, pen at 0): the glyph, the pen, the advance, ascender and descender.
  Rect box = g.bbox_px;
  box.include(Vec2{0, -g.ascender * scale});
  box.include(Vec2{g.advance_px, -g.descender * scale});
  auto has = [&](const char* l) { return layers.count(l) > 0; };
  const Rgba kFill{205, 210, 230, 255}, kOutline{30, 50, 140, 255}, kHandle{150, 150, 150, 255}, kOn{20, 20, 20, 255},
      kOff{200, 60, 20, 255}, kImplied{20, 150, 60, 255}, kGridColor{225, 225, 225, 255}, kMetric{200, 40, 40, 255},
      kPolyline{180, 40, 180, 255}, kHull{255, 200, 60, 90}, kStart{20, 150, 60, 255}, kText{40, 40, 40, 255};
  // The legend: a title and a line per layer drawn, set in the bundled font; the picture is at least as
  // wide as its longest line, so that nothing is cut on a narrow glyph.
  const std::string title = "glyph " + std::to_string(g.glyph) + (g.name.empty() ? "" : " " + g.name) + ", " + exact_number(g.px) + " px";
  const std::pair<const char*, std::pair<const char*, Rgba>> entries[] = {
      {"points", {"on-curve point (filled), off-curve (hollow), implied on-curve (green)", kOn}},
      {"handles", {"handles from on-curve to off-curve points", kHandle}},
      {"start", {"contour start and direction", kStart}},
      {"metrics", {"baseline, origin, advance (red); bbox (blue)", kMetric}},
      {"polyline", {"flattened polyline and its vertices", kPolyline}},
      {"grid", {"pixel grid at the glyph size", {160, 160, 160, 255}}},
  };
  double legend_width = 0;
  if (has("legend")) {
    legend_width = label_width(title, 14);
    for (const auto& [layer, entry] : entries)
      if (has(layer)) legend_width = std::max(legend_width, label_width(entry.first, 12));
  }
  const int w = static_cast<int>(std::ceil(std::max(box.width() * zoom + 2 * kMargin, legend_width + 20)));
  const int h = static_cast<int>(std::ceil(box.height() * zoom + 2 * kMargin + 18 * 7));
  Scene scene(w, h, {255, 255, 255, 255});
  const double top = 18 * 7;  // room for the legend
  auto map = [&](Vec2 p) { return Vec2{kMargin + (p.x - box.x0) * zoom, top + kMargin + (p.y - box.y0) * zoom}; };
  auto from_units = [&](Vec2 u) { return map({u.x * scale, -u.y * scale}); };

  if (has("grid")) {
    for (double x = std::floor(box.x0); x <= box.x1; ++x) scene.stroke({map({x, box.y0}), map({x, box.y1})}, 1, kGridColor);
    for (double y = std::floor(box.y0); y <= box.y1; ++y) scene.stroke({map({box.x0, y}), map({box.x1, y})}, 1, kGridColor);
  }
  // Our segments, in canvas pixels.
  std::vector<Outline> contours;
  Outline all;
  for (const ContourInfo& ci : g.contours) {
    Outline one;
    if (ci.segments.empty()) continue;
    one.move_to(from_units(ci.segments.front().p[0]));
    all.move_to(from_units(ci.segments.front().p[0]));
    for (const Segment& s : ci.segments) {
      if (s.kind == SegmentKind::Line) {
        one.line_to(from_units(s.p[1]));
        all.line_to(from_units(s.p[1]));
      } else if (s.kind == SegmentKind::Quad) {
        one.quad_to(from_units(s.p[1]), from_units(s.p[2]));
        all.quad_to(from_units(s.p[1]), from_units(s.p[2]));
      } else {
        one.cubic_to(from_units(s.p[1]), from_units(s.p[2]), from_units(s.p[3]));
        all.cubic_to(from_units(s.p[1]), from_units(s.p[2]), from_units(s.p[3]));
      }
    }
    contours.push_back(std::move(one));
  }
  if (has("fill")) scene.fill(all, kFill);
  if (has("hull"))
    for (const ContourInfo& ci : g.contours)
      for (const Segment& s : ci.segments) {
        if (s.kind == SegmentKind::Line) continue;
        std::vector<Vec2> pts;
        for (int k = 0; k <= s.degree(); ++k) pts.push_back(from_units(s.p[k]));
        const auto hull = convex_hull(pts);
        Outline o;
        for (std::size_t i = 0; i < hull.size(); ++i) i ? o.line_to(hull[i]) : o.move_to(hull[i]);
        scene.fill(std::move(o), kHull);
      }
  if (has("metrics")) {
    scene.stroke({map({box.x0, 0}), map({box.x1, 0})}, 1.5, kMetric, false, true);  // baseline
    scene.stroke({map({g.advance_px, box.y0}), map({g.advance_px, box.y1})}, 1.5, kMetric, false, true);
    scene.stroke({map({0, box.y0}), map({0, box.y1})}, 1, {230, 150, 150, 255}, false, true);
    if (!g.bbox_px.empty())
      scene.stroke({map({g.bbox_px.x0, g.bbox_px.y0}), map({g.bbox_px.x1, g.bbox_px.y0}), map({g.bbox_px.x1, g.bbox_px.y1}),
                    map({g.bbox_px.x0, g.bbox_px.y1})},
                   1, {120, 120, 200, 255}, true, true);
    scene.dot(map({0, 0}), 5, kMetric);
  }
  if (has("outline")) {
    Polygons polys;
    for (const Outline& o : contours) {
      flatten(o, kDrawTolerancePx, polys);
      if (polys.count()) scene.stroke(std::vector<Vec2>(polys.points.begin(), polys.points.end()), 2, kOutline, true);
    }
  }
  if (has("polyline")) {
    Polygons polys;
    for (const Outline& o : contours) {
      Outline at_size = o;  // canvas pixels = glyph pixels x zoom: flatten at the inspected tolerance
      flatten(at_size, std::max(kMinTolerancePx, g.tolerance_px * zoom), polys);
      for (std::size_t i = 0; i < polys.count(); ++i) {
        const auto p = polys.polygon(i);
        scene.stroke(std::vector<Vec2>(p.begin(), p.end()), 1, kPolyline, true);
        for (Vec2 v : p) scene.dot(v, 1.5, kPolyline);
      }
    }
  }
  for (const ContourInfo& ci : g.contours) {
    if (has("handles"))
      for (const Segment& s : ci.segments) {
        if (s.kind == SegmentKind::Quad) scene.stroke({from_units(s.p[0]), from_units(s.p[1]), from_units(s.p[2])}, 1, kHandle);
        if (s.kind == SegmentKind::Cubic) {
          scene.stroke({from_units(s.p[0]), from_units(s.p[1])}, 1, kHandle);
          scene.stroke({from_units(s.p[2]), from_units(s.p[3])}, 1, kHandle);
        }
      }
    if (has("start") && !ci.points.empty() && !ci.segments.empty()) {
      const Vec2 a = from_units(ci.segments.front().p[0]);
      const Segment& first = ci.segments.front();
      const Vec2 towards = from_units(first.p[1]);
      const Vec2 d = towards - a;
      if (length(d) > 0) {
        const Vec2 u = d / length(d), n{-u.y, u.x};
        const Vec2 tip = a + 18.0 * u;
        scene.stroke({a, tip}, 2, kStart);
        scene.stroke({tip - 6.0 * u + 4.0 * n, tip, tip - 6.0 * u - 4.0 * n}, 2, kStart);
      }
      scene.dot(a, 7, {0, 0, 0, 0}, kStart, 2);
    }
    if (has("points")) {
      for (const RawPoint& p : ci.points) {
        const Vec2 c = from_units({double(p.x), double(p.y)});
        if (p.tag == "on")
          scene.dot(c, 4, kOn);
        else
          scene.dot(c, 4, {255, 255, 255, 255}, kOff, 1.5);
      }
      for (Vec2 q : ci.implied) scene.dot(from_units(q), 2.5, kImplied);
    }
    if (has("numbers"))
      for (const RawPoint& p : ci.points) scene.label(from_units({double(p.x), double(p.y)}) + Vec2{5, -5}, std::to_string(p.index), 11, kText);
  }
  if (has("legend")) {
    scene.label({10, 20}, title, 14, kText);
    double y = 40;
    for (const auto& [layer, entry] : entries)
      if (has(layer)) {
        scene.label({10, y}, entry.first, 12, entry.second);
        y += 17;
      }
  }
  return scene;
}

}  // namespace glyphscan
