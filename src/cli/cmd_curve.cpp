// glyphscan curve: the lecture's figures, drawn by our own stroker and filler (PNG) or as SVG.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "args.hpp"
#include "commands.hpp"
#include "glyphscan/font/draw.hpp"
#include "glyphscan/raster/intersect.hpp"
#include "glyphscan/tools/spline.hpp"

namespace glyphscan::cli {
namespace {

constexpr OptionSpec kOptions[] = {
    {"--bezier", "PTS", "a Bezier curve of any degree: control points \"x,y x,y ...\" (repeatable)"},
    {"--hermite", "PTS", "a cubic Hermite curve: \"P0 P1 T0 T1\" (points, then tangents)"},
    {"--catmull-rom", "PTS", "a Catmull-Rom spline through the points"},
    {"--tension", "T", "Catmull-Rom tension, 0 (default) to 1"},
    {"--polygon", "PTS", "a polygon for --chaikin"},
    {"--chaikin", "N", "Chaikin corner cutting, N iterations, of --polygon"},
    {"--closed", nullptr, "the Catmull-Rom spline or the Chaikin polygon is closed"},
    {"--construction", "T", "de Casteljau's pyramid at parameter T"},
    {"--split", "T", "subdivision at T: the two halves and their control polygons"},
    {"--extrapolate", "A,B", "draw the curve over [A, B]; outside [0, 1] dashed"},
    {"--hull", nullptr, "the convex hull of the control points"},
    {"--bounds", nullptr, "the tight bounding box (solid) and the control box (dashed)"},
    {"--intersect", nullptr, "mark where the --bezier curves cross each other and themselves"},
    {"--show-tangents", nullptr, "tangent vectors (Hermite, Catmull-Rom)"},
    {"--basis", "KIND", "plot basis functions instead: bernstein:N or hermite"},
    {"--canvas", "WxH", "picture size in pixels (default 800x600)"},
    {"--output,-o", "FILE", ".png (our filler), .svg, or - for PNG on standard output"},
};

constexpr CommandSpec kSpec = {
    "curve",
    "Draws Bezier curves, Hermite curves, Catmull-Rom splines, Chaikin's corner cutting and basis functions\n"
    "the way the lecture's figures do. Coordinates are in any units, y up; the drawing is fitted to the canvas.",
    "glyphscan curve --bezier \"0,0 30,100 70,100 100,0\" [--construction 0.5] [--split T] [--hull] -o FILE",
    kOptions,
};

constexpr std::size_t kMaxPolygonPointsArg = 10000;
constexpr int kMaxChaikinIterations = 10;
constexpr double kMaxUserCoordinate = 1e9;
constexpr int kCurveSamples = 600;
constexpr double kMarginPx = 40;

const Rgba kInk{20, 60, 160, 255}, kGray{150, 150, 150, 255}, kLight{200, 200, 200, 255}, kRed{200, 40, 40, 255},
    kGreen{20, 140, 60, 255}, kOrange{230, 120, 20, 255}, kHullFill{90, 140, 230, 50}, kBlack{30, 30, 30, 255};
const Rgba kPalette[] = {{150, 150, 150, 255}, {230, 120, 20, 255}, {20, 140, 60, 255}, {140, 60, 180, 255},
                         {0, 150, 170, 255},   {200, 40, 40, 255},  {120, 90, 40, 255}};

std::vector<Vec2> parse_points(const std::string& option, const std::string& text, std::size_t max_points) {
  std::vector<Vec2> pts;
  std::istringstream in(text);
  std::string token;
  while (in >> token) {
    const std::size_t comma = token.find(',');
    if (comma == std::string::npos || token.find(',', comma + 1) != std::string::npos)
      throw Error(option + ": token '" + token + "' is not a point x,y");
    const double x = parse_number(option + " point '" + token + "'", token.substr(0, comma), -kMaxUserCoordinate, kMaxUserCoordinate);
    const double y = parse_number(option + " point '" + token + "'", token.substr(comma + 1), -kMaxUserCoordinate, kMaxUserCoordinate);
    pts.push_back({x, y});
    if (pts.size() > max_points) throw Error(option + ": more than " + std::to_string(max_points) + " points");
  }
  return pts;
}

// User space (y up) -> pixels (y down), fitted to the canvas with a margin, aspect ratio kept.
struct View {
  Rect box;
  double scale = 1, ox = 0, oy = 0;
  int height = 0;
  View(Rect b, int w, int h) : box(b), height(h) {
    if (box.empty()) box.include(Vec2{0, 0});
    const double bw = std::max(box.width(), 1e-9), bh = std::max(box.height(), 1e-9);
    scale = std::min((w - 2 * kMarginPx) / bw, (h - 2 * kMarginPx) / bh);
    ox = (w - bw * scale) / 2;
    oy = (h - bh * scale) / 2;
  }
  Vec2 operator()(Vec2 p) const { return {ox + (p.x - box.x0) * scale, height - (oy + (p.y - box.y0) * scale)}; }
  std::vector<Vec2> operator()(const std::vector<Vec2>& ps) const {
    std::vector<Vec2> out;
    for (Vec2 p : ps) out.push_back((*this)(p));
    return out;
  }
};

std::vector<Vec2> sample(const Bezier& b, double t0, double t1) {
  std::vector<Vec2> pts;
  for (int k = 0; k <= kCurveSamples; ++k) pts.push_back(eval(b, t0 + (t1 - t0) * k / kCurveSamples));
  return pts;
}

void arrow(Scene& s, Vec2 from, Vec2 to, Rgba color) {
  s.stroke({from, to}, 2, color);
  const Vec2 d = to - from;
  const double len = length(d);
  if (len < 1) return;
  const Vec2 u = d / len, n{-u.y, u.x};
  const double head = std::min(10.0, len / 3);
  s.stroke({to - head * u + 0.5 * head * n, to, to - head * u - 0.5 * head * n}, 2, color);
}

void control_polygon(Scene& s, const View& v, const std::vector<Vec2>& pts, Rgba color) {
  s.stroke(v(pts), 1.5, color, false, true);
  for (Vec2 p : pts) s.dot(v(p), 4, {255, 255, 255, 255}, color, 2);
}

void draw_basis(Scene& s, const std::string& kind, std::vector<std::string>& legend) {
  std::vector<std::vector<double>> curves;
  std::vector<std::string> names;
  if (kind == "hermite") {
    for (int i = 0; i < 4; ++i) names.push_back(std::string("H").append(std::to_string(i)));
    curves.resize(4);
    for (int k = 0; k <= kCurveSamples; ++k) {
      const auto h = hermite_basis(static_cast<double>(k) / kCurveSamples);
      for (int i = 0; i < 4; ++i) curves[i].push_back(h[i]);
    }
  } else if (kind.rfind("bernstein:", 0) == 0) {
    const int n = static_cast<int>(parse_integer("--basis degree", kind.substr(10), 1, kMaxBezierDegree));
    curves.resize(n + 1);
    for (int i = 0; i <= n; ++i) {
      names.push_back(std::string("B").append(std::to_string(i)).append(",").append(std::to_string(n)));
      for (int k = 0; k <= kCurveSamples; ++k) curves[i].push_back(bernstein(i, n, static_cast<double>(k) / kCurveSamples));
    }
  } else {
    throw Error("--basis: '" + kind + "' is not bernstein:N or hermite");
  }
  Rect box{0, -0.25, 1, 1.05};
  const View v(box, s.width(), s.height());
  s.stroke({v({0, 0}), v({1, 0})}, 1.5, kGray);
  s.stroke({v({0, -0.25}), v({0, 1.05})}, 1.5, kGray);
  s.stroke({v({0, 1}), v({1, 1})}, 1, kLight, false, true);
  s.label(v({1, 0}) + Vec2{4, 4}, "t", 14, kBlack);
  s.label(v({0, 1}) + Vec2{-30, 5}, "1", 14, kBlack);
  for (std::size_t i = 0; i < curves.size(); ++i) {
    std::vector<Vec2> pts;
    for (int k = 0; k <= kCurveSamples; ++k) pts.push_back(v({static_cast<double>(k) / kCurveSamples, curves[i][k]}));
    const Rgba c = kPalette[(i + 1) % std::size(kPalette)];
    s.stroke(pts, 2.5, c);
    legend.push_back(names[i]);
    s.label({s.width() - 110.0, 30.0 + 20 * i}, names[i], 14, c);
  }
}

}  // namespace

int run_curve(std::span<const std::string> argv) {
  const std::optional<Args> parsed = parse_command(argv, kSpec);
  if (!parsed) return 0;
  const Args& args = *parsed;
  const auto output = args.value("--output");
  if (!output) throw Error("an output file is required: -o FILE.png or FILE.svg (- for PNG on standard output)");
  const bool svg = output_format(*output, {OutputFormat::Png, OutputFormat::Svg}) == OutputFormat::Svg;
  int w = 800, h = 600;
  if (const auto c = args.value("--canvas")) std::tie(w, h) = parse_dimensions("--canvas", *c);
  Scene scene(w, h, {255, 255, 255, 255});
  std::vector<std::string> legend;

  if (const auto basis = args.value("--basis")) {
    draw_basis(scene, *basis, legend);
    scene.write(*output, svg);
    std::fprintf(status_stream(*output), "%s: %s basis functions\n", output->c_str(), basis->c_str());
    return 0;
  }

  std::vector<Bezier> beziers;
  for (const std::string& text : args.values("--bezier")) {
    Bezier b{parse_points("--bezier", text, kMaxBezierDegree + 1)};
    if (b.points.size() < 2) throw Error("--bezier: '" + text + "' needs at least 2 points");
    beziers.push_back(std::move(b));
  }
  std::vector<Hermite> hermites;
  bool show_hermite_points = false;
  if (const auto text = args.value("--hermite")) {
    const auto p = parse_points("--hermite", *text, 4);
    if (p.size() != 4) throw Error("--hermite: give exactly 4 points: P0 P1 T0 T1");
    hermites.push_back({p[0], p[1], p[2], p[3]});
    show_hermite_points = true;
  }
  std::vector<Vec2> through;
  if (const auto text = args.value("--catmull-rom")) {
    through = parse_points("--catmull-rom", *text, kMaxPolygonPointsArg);
    if (through.size() < 2) throw Error("--catmull-rom: needs at least 2 points");
    const double tension = number_option(args, "--tension", 0, 0, 1);
    for (const Hermite& seg : catmull_rom(through, tension, args.flag("--closed"))) hermites.push_back(seg);
  }
  std::vector<Vec2> polygon;
  if (const auto text = args.value("--polygon")) polygon = parse_points("--polygon", *text, kMaxPolygonPointsArg);
  const int chaikin_n = static_cast<int>(integer_option(args, "--chaikin", 0, 0, kMaxChaikinIterations));
  if (args.value("--chaikin") && polygon.size() < 2) throw Error("--chaikin needs --polygon with at least 2 points");
  if (beziers.empty() && hermites.empty() && polygon.empty())
    throw Error("nothing to draw: give --bezier, --hermite, --catmull-rom, --polygon or --basis");

  double ext0 = 0, ext1 = 1;
  if (const auto e = args.value("--extrapolate")) {
    const Vec2 r = parse_point("--extrapolate", *e);
    ext0 = std::min(r.x, 0.0);
    ext1 = std::max(r.y, 1.0);
    constexpr double kMaxExtrapolation = 10;
    if (ext0 < -kMaxExtrapolation || ext1 > 1 + kMaxExtrapolation) throw Error("--extrapolate: stay within [-10, 11]");
  }

  // Everything that will be drawn decides the view.
  Rect box;
  for (const Bezier& b : beziers) {
    box.include(control_box(b));
    for (Vec2 p : sample(b, ext0, ext1)) box.include(p);
  }
  for (const Hermite& hm : hermites) {
    const CubicBezier c = to_bezier(hm);
    box.include(bounds_of(std::vector<Vec2>{c.p0, c.p1, c.p2, c.p3}));
    if (show_hermite_points || args.flag("--show-tangents")) {
      box.include(hm.p0 + hm.t0 / 3.0);
      box.include(hm.p1 + hm.t1 / 3.0);
    }
  }
  box.include(bounds_of(polygon));
  const View v(box, w, h);

  for (const Bezier& b : beziers) {
    if (args.flag("--hull")) {
      const std::vector<Vec2> hull = convex_hull(b.points);
      Outline o;
      for (std::size_t i = 0; i < hull.size(); ++i) i == 0 ? o.move_to(v(hull[i])) : o.line_to(v(hull[i]));
      scene.fill(std::move(o), kHullFill);
      scene.stroke(v(hull), 1.5, {90, 140, 230, 255}, true);
      legend.push_back("convex hull");
    }
    if (args.flag("--bounds")) {
      for (const auto& [r, dashed] : {std::pair{tight_box(b), false}, std::pair{control_box(b), true}})
        scene.stroke(v(std::vector<Vec2>{{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}}), 1.5, kOrange, true, dashed);
      legend.push_back("tight box, control box (dashed)");
    }
    if (const auto t = args.value("--split")) {
      const double s = parse_number("--split", *t, 0, 1);
      const auto [left, right] = split(b, s);
      scene.stroke(v(sample(left, 0, 1)), 3, kRed);
      scene.stroke(v(sample(right, 0, 1)), 3, kGreen);
      control_polygon(scene, v, left.points, kRed);
      control_polygon(scene, v, right.points, kGreen);
      scene.dot(v(eval(b, s)), 6, kBlack);
      legend.push_back("split at t = " + *t + ": left (red), right (green)");
      continue;
    }
    control_polygon(scene, v, b.points, kGray);
    if (ext0 < 0) scene.stroke(v(sample(b, ext0, 0)), 2.5, kInk, false, true);
    if (ext1 > 1) scene.stroke(v(sample(b, 1, ext1)), 2.5, kInk, false, true);
    scene.stroke(v(sample(b, 0, 1)), 3, kInk);
    if (const auto t = args.value("--construction")) {
      const double s = parse_number("--construction", *t, -10, 11);
      const auto levels = de_casteljau_pyramid(b, s);
      for (std::size_t k = 1; k < levels.size(); ++k) {
        const Rgba c = kPalette[k % std::size(kPalette)];
        if (levels[k].size() > 1) scene.stroke(v(levels[k]), 1.5, c);
        for (Vec2 p : levels[k]) scene.dot(v(p), k + 1 == levels.size() ? 6 : 3.5, c);
      }
      legend.push_back("de Casteljau at t = " + *t);
    }
  }
  if (args.flag("--intersect")) {
    int found = 0;
    for (std::size_t i = 0; i < beziers.size(); ++i) {
      std::vector<Intersection> hits = self_intersections(beziers[i]);
      for (std::size_t j = i + 1; j < beziers.size(); ++j) {
        const auto more = intersect(beziers[i], beziers[j]);
        hits.insert(hits.end(), more.begin(), more.end());
      }
      for (const Intersection& x : hits) scene.dot(v(x.point), 7, {0, 0, 0, 0}, kRed, 2.5);
      found += static_cast<int>(hits.size());
    }
    legend.push_back(std::to_string(found) + " intersection" + (found == 1 ? "" : "s"));
    std::fprintf(status_stream(*output), "%d intersection%s\n", found, found == 1 ? "" : "s");
  }

  for (const Hermite& hm : hermites) {
    scene.stroke(v(sample(to_bezier(to_bezier(hm)), 0, 1)), 3, kInk);
    if (args.flag("--show-tangents") || show_hermite_points) {
      arrow(scene, v(hm.p0), v(hm.p0 + hm.t0 / 3.0), kOrange);
      arrow(scene, v(hm.p1), v(hm.p1 + hm.t1 / 3.0), kOrange);
    }
    scene.dot(v(hm.p0), 5, kBlack);
    scene.dot(v(hm.p1), 5, kBlack);
  }
  if (!hermites.empty()) legend.push_back(through.empty() ? "Hermite curve, tangents / 3" : "Catmull-Rom spline");

  if (!polygon.empty()) {
    const bool closed = args.flag("--closed");
    scene.stroke(v(polygon), 1.5, kGray, closed, true);
    for (Vec2 p : polygon) scene.dot(v(p), 4, kGray);
    for (int it = 1; it <= chaikin_n; ++it) {
      const auto cut = chaikin(polygon, it, closed);
      const bool last = it == chaikin_n;
      scene.stroke(v(cut), last ? 3 : 1.5, last ? kInk : kPalette[it % std::size(kPalette)], closed);
    }
    legend.push_back("Chaikin, " + std::to_string(chaikin_n) + " iteration" + (chaikin_n == 1 ? "" : "s"));
  }
  for (std::size_t i = 0; i < legend.size(); ++i) scene.label({12, 22.0 + 18 * i}, legend[i], 13, kBlack);
  scene.write(*output, svg);
  std::fprintf(status_stream(*output), "%s: %dx%d\n", output->c_str(), w, h);
  return 0;
}

}  // namespace glyphscan::cli
