// glyphscan inspect: a glyph's control points listed (text, JSON) or drawn (SVG, PNG through our filler).
#include <cstdio>
#include <sstream>

#include "args.hpp"
#include "commands.hpp"
#include "glyphscan/font/file_io.hpp"
#include "glyphscan/tools/inspect.hpp"

namespace glyphscan::cli {
namespace {

constexpr OptionSpec kOptions[] = {
    {"--index", "N", "glyph index instead of a character"},
    GLYPHSCAN_FONT_OPTIONS,
    {"--size", "PX", "pixel size for pixel coordinates, the polyline and the grid (default 64)"},
    {"--tolerance", "PX", "flattening tolerance for the polyline vertex counts (default 0.1)"},
    {"--json", "FILE", "the listing as JSON ('-' for standard output)"},
    {"--show", "LAYERS", "drawing layers, comma-separated: fill,outline,points,handles,numbers,start,grid,metrics,polyline,hull,legend (or all)"},
    {"--zoom", "Z", "drawing pixels per glyph pixel (default: about 600 px tall)"},
    {"--output,-o", "FILE", ".svg or .png (- for PNG on standard output): a drawing; .json or .txt: the listing; default: the listing on stdout"},
};

constexpr CommandSpec kSpec = {
    "inspect",
    "Lists a glyph's raw FreeType points (font units, tags, indices), implied on-curve points, our segments,\n"
    "contour directions and areas, metrics and components; or draws them like FreeType's ftgrid.",
    "glyphscan inspect [CHAR] [--index N] [--font F] [--json FILE] [--show LAYERS] [-o FILE.svg|.png]",
    kOptions,
};

constexpr double kDefaultDrawingHeightPx = 600;

}  // namespace

int run_inspect(std::span<const std::string> argv) {
  const std::optional<Args> parsed = parse_command(argv, kSpec);
  if (!parsed) return 0;
  const Args& args = *parsed;
  const double size = number_option(args, "--size", 64, kMinPixelSize, kMaxPixelSize);
  const double tolerance = number_option(args, "--tolerance", kDefaultTolerancePx, kMinTolerancePx, kMaxTolerancePx);
  const Hinting hinting = parse_hinting(args.value("--hinting").value_or("none"));
  std::set<std::string> layers = kDefaultInspectLayers;
  if (const auto show = args.value("--show")) {
    layers.clear();
    std::stringstream in(*show);
    std::string layer;
    while (std::getline(in, layer, ',')) {
      if (layer == "all") {
        layers = kInspectLayers;
        continue;
      }
      if (!kInspectLayers.count(layer)) throw Error("--show: '" + layer + "' is not a layer (see glyphscan inspect --help)");
      layers.insert(layer);
    }
  }
  Font font = open_font_option(args);
  const unsigned glyph = glyph_option(args, font);
  const GlyphInfo info = inspect_glyph(font, glyph, size, hinting, tolerance);

  const auto output = args.value("--output");
  if (const auto json = args.value("--json")) {
    write_text_file(*json, inspect_json(info));
    if (!output) return 0;
  }
  const OutputFormat out_format = output ? output_format(*output, {OutputFormat::Png, OutputFormat::Svg, OutputFormat::Json, OutputFormat::Text})
                                         : OutputFormat::Text;
  if (output && (out_format == OutputFormat::Png || out_format == OutputFormat::Svg)) {
    const double extent = std::max({info.bbox_px.height(), info.px, 1.0});
    const double zoom = number_option(args, "--zoom", std::max(1.0, kDefaultDrawingHeightPx / extent), 0.01, 1000);
    const Scene scene = draw_glyph(font, info, layers, zoom);
    scene.write(*output, out_format == OutputFormat::Svg);
    std::fprintf(status_stream(*output), "%s: glyph %u, %dx%d\n", output->c_str(), glyph, scene.width(), scene.height());
    return 0;
  }
  const bool json = output && out_format == OutputFormat::Json;
  const std::string text = json ? inspect_json(info) : inspect_text(info);
  if (output)
    write_text_file(*output, text);
  else
    std::fputs(text.c_str(), stdout);
  return 0;
}

}  // namespace glyphscan::cli
