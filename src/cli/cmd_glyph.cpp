// glyphscan glyph: one glyph through our pipeline (or FreeType's rasterizer) to an 8-bit gray PNG.
#include <cstdio>
#include <optional>

#include "args.hpp"

#include <ft2build.h>
#include FT_OUTLINE_H
#include "commands.hpp"
#include "glyphscan/font/freetype.hpp"
#include "glyphscan/font/glyph.hpp"
#include "glyphscan/font/json.hpp"
#include "glyphscan/font/paint.hpp"
#include "glyphscan/font/png.hpp"
#include "glyphscan/raster/distance.hpp"
#include "glyphscan/raster/flatten.hpp"
#include "glyphscan/raster/raster.hpp"
#include "glyphscan/tools/compare.hpp"

namespace glyphscan::cli {
namespace {

constexpr double kDefaultGlyphSizePx = 64;

constexpr OptionSpec kOptions[] = {
    {"--index", "N", "glyph index instead of a character"},
    GLYPHSCAN_FONT_OPTIONS,
    {"--size", "PX", "pixel size (em height), default 64"},
    {"--engine", "NAME", "ours (default), freetype (FreeType's smooth rasterizer on the same outline) or truth (the exact coverage compare --truth uses)", "ours,freetype,truth"},
    {"--mode", "MODE", "gray (default: coverage), lcd or lcd-v (sub-pixel coverage as RGB, as FreeType's LCD modes), or sdf (a signed distance field, positive inside: FreeType's bytes in a PNG, or pixels as floats in a .pfm or .npy)", "gray,lcd,lcd-v,sdf"},
    {"--lcd-filter", "NAME", "with --mode lcd or lcd-v: FreeType's filter across the sub-pixels, default (8 77 86 77 8), light (0 85 86 85 0) or none", "default,light,none"},
    {"--bgr", nullptr, "with --mode lcd or lcd-v: the panel's sub-pixels are blue, green, red"},
    {"--spread", "PX", "with --mode sdf: how far the field reaches either way, 2 to 32 (default 8; whole pixels for --engine freetype)"},
    GLYPHSCAN_FREETYPE_OVERLAP_OPTION,
    {"--fill", "RULE", "auto (the outline's own, default), nonzero or evenodd", "auto,nonzero,evenodd"},
    GLYPHSCAN_FLATTEN_OPTIONS,
    {"--canvas", "WxH", "canvas size; default: the glyph's pixel box plus a 2 px margin"},
    {"--origin", "X,Y", "pen position on the canvas in pixels, y down (with --canvas; fractions allowed)"},
    {"--zoom,--scale", "K", "enlarge the result K times, nearest neighbour, for viewing, as inspect's --zoom"},
    {"--invert", nullptr, "dark ink on white instead of coverage (0 = no ink)"},
    {"--color", nullptr, "the glyph's colour form (COLR layers, colour bitmaps) as an RGBA PNG; fonts of colour bitmaps alone open too"},
    {"--palette", "N", "with --color: the CPAL palette (default 0)"},
    {"--output,-o", "FILE", "the PNG to write (required; - for standard output); with --mode sdf also .pfm or .npy"},
};

constexpr CommandSpec kSpec = {
    "glyph",
    "Renders one glyph (a character, or --index) to an 8-bit gray PNG: 0 = no ink, 255 = full coverage; or\n"
    "its signed distance field (--mode sdf), exact where contours overlap, in FreeType's bytes or as floats.",
    "glyphscan glyph [CHAR] [--index N] [--font PATH] [--size PX] [--engine ours|freetype|truth] [--mode gray|lcd|lcd-v|sdf] -o FILE.png",
    kOptions,
};

// --mode lcd, lcd-v: the sub-pixels' coverage as an RGB picture, on FreeType's LCD grid.
int run_lcd_glyph(const Args& args, const std::string& output, double size, Hinting hinting, Engine engine, const Flattening& flattening,
                  int scale) {
  refuse_options(args, {"--canvas", "--origin", "--fill", "--invert", "--color", "--freetype-overlap"}, "--mode lcd or lcd-v");
  output_format(output, {OutputFormat::Png});
  LcdOptions o;
  o.vertical = args.value("--mode") == "lcd-v";
  o.filter = parse_name(kLcdFilterNames, args.value("--lcd-filter").value_or("default"), "--lcd-filter");
  o.bgr = args.flag("--bgr");
  o.engine = engine;
  o.flattening = flattening;
  o.hinting = hinting;
  Font font = open_font_option(args);
  const unsigned glyph = glyph_option(args, font);
  const LcdGlyph lcd = render_glyph_lcd(font, glyph, size, o);
  RgbaImage image = lcd.image;
  if (scale > 1) image = scale_nearest(image, scale);
  write_png(output, image);
  std::fprintf(status_stream(output), "%s: glyph %u at %s px, %s sub-pixels (%s filter%s), %dx%d, engine %s\n", output.c_str(), glyph,
               exact_number(size).c_str(), o.vertical ? "vertical" : "horizontal", name_of(kLcdFilterNames, o.filter), o.bgr ? ", BGR" : "",
               image.width(), image.height(), name_of(engine));
  return 0;
}

// --mode sdf: the glyph's distance field on FreeType's sdf grid (its pixel box grown by the spread).
int run_sdf_glyph(const Args& args, const std::string& output, double size, Hinting hinting, Engine engine, int scale) {
  refuse_options(args, {"--canvas", "--origin", "--fill", "--invert", "--color", "--freetype-overlap", "--flatten", "--tolerance"}, "--mode sdf");
  const OutputFormat format = output_format(output, {OutputFormat::Png, OutputFormat::Pfm, OutputFormat::Npy});
  const double spread = number_option(args, "--spread", kDefaultSpreadPx, kMinSpreadPx, kMaxSpreadPx);
  Font font = open_font_option(args);
  const unsigned glyph = glyph_option(args, font);
  const GlyphField field = render_glyph_sdf(font, glyph, size, spread, engine, hinting);
  if (format == OutputFormat::Png) {
    write_png(output, scale > 1 ? scale_nearest(field.bytes, scale) : field.bytes);
  } else {
    if (scale > 1) throw Error("--zoom enlarges pictures: it goes with a PNG, not a field of floats");
    (format == OutputFormat::Pfm ? write_pfm : write_npy)(output, field.field.width, field.field.height, field.field.distances);
  }
  std::fprintf(status_stream(output), "%s: glyph %u at %s px, distance field of spread %s px, %dx%d, engine %s\n", output.c_str(), glyph,
               exact_number(size).c_str(), exact_number(spread).c_str(), field.field.width, field.field.height, name_of(engine));
  return 0;
}

// --color: the colour form over a transparent canvas (the glyph's box and the margin), straight alpha.
int run_color_glyph(const Args& args, const std::string& output, double size, Hinting hinting, const Flattening& flattening) {
  refuse_options(args, {"--engine", "--canvas", "--origin", "--fill", "--invert", "--freetype-overlap"}, "--color");
  const std::string spec = args.value("--font").value_or("");
  Font font = spec.empty() ? Font::open_default() : open_font_spec(args, spec, FontNeeds::OutlinesOrColor);
  apply_instance_options(args, font);
  const unsigned glyph = glyph_option(args, font);
  font.set_pixel_size(size);
  PaintOptions paint;
  paint.palette = static_cast<int>(integer_option(args, "--palette", 0, 0, 65535));
  paint.hinting = hinting;
  paint.flattening = flattening;
  const std::optional<ColorGlyph> painted = paint_color_glyph(font, glyph, {0, 0}, paint);
  if (!painted) throw Error("glyph " + std::to_string(glyph) + " of '" + font.name() + "' has no colour form (no COLR layers or colour bitmap)");
  const RgbaImage straight = unpremultiplied(painted->pixels);
  RgbaImage image(straight.width() + 2 * kGlyphMarginPx, straight.height() + 2 * kGlyphMarginPx);
  for (int y = 0; y < straight.height(); ++y)
    for (int x = 0; x < straight.width(); ++x) image.at(x + kGlyphMarginPx, y + kGlyphMarginPx) = straight.at(x, y);
  const int scale = static_cast<int>(integer_option(args, "--zoom", 1, 1, 64));
  if (scale > 1) image = scale_nearest(image, scale);
  write_png(output, image);
  std::fprintf(status_stream(output), "%s: glyph %u at %s px in colour, %dx%d\n", output.c_str(), glyph, exact_number(size).c_str(), image.width(), image.height());
  return 0;
}

}  // namespace

int run_glyph(std::span<const std::string> argv) {
  const std::optional<Args> parsed = parse_command(argv, kSpec);
  if (!parsed) return 0;
  const Args& args = *parsed;
  const auto output = args.value("--output");
  if (!output) throw Error("an output file is required: -o FILE.png, or -o - for PNG on standard output");
  const std::string mode = args.value("--mode").value_or("gray");
  const bool sdf = mode == "sdf", lcd = mode == "lcd" || mode == "lcd-v";
  if (!sdf && args.value("--spread")) throw Error("--spread goes with --mode sdf");
  if (!lcd && (args.value("--lcd-filter") || args.flag("--bgr"))) throw Error("--lcd-filter and --bgr go with --mode lcd or lcd-v");
  if (!sdf) output_format(*output, {OutputFormat::Png});
  const Engine engine = engine_option(args);
  check_engine_options(args, engine);
  const std::optional<FillRule> fill = parse_fill(args.value("--fill").value_or("auto"));
  const Flattening flattening = flattening_option(args);
  const Hinting hinting = parse_hinting(args.value("--hinting").value_or("none"));
  const int scale = static_cast<int>(integer_option(args, "--zoom", 1, 1, 64));
  const double size = number_option(args, "--size", kDefaultGlyphSizePx, kMinPixelSize, kMaxPixelSize);

  if (sdf) return run_sdf_glyph(args, *output, size, hinting, engine, scale);
  if (lcd) return run_lcd_glyph(args, *output, size, hinting, engine, flattening, scale);
  if (args.flag("--color")) return run_color_glyph(args, *output, size, hinting, flattening);
  if (args.value("--palette")) throw Error("--palette goes with --color");
  Font font = open_font_option(args);
  const unsigned glyph = glyph_option(args, font);
  GlyphOptions options;
  options.engine = engine;
  options.flattening = flattening;
  options.fill = fill;
  options.hinting = hinting;
  options.freetype_overlap = freetype_overlap_option(args);
  if (const auto canvas = args.value("--canvas")) {
    options.canvas = parse_dimensions("--canvas", *canvas);
    options.origin = parse_point("--origin", args.value("--origin").value_or("0,0"));
  } else if (args.value("--origin")) {
    throw Error("--origin goes with --canvas WxH");
  }
  GlyphImage rendered = render_glyph(font, glyph, size, options);
  if (options.canvas) warn_outside_canvas("glyph", "the glyph's box", rendered.ink_box, rendered.image.width(), rendered.image.height());
  GrayImage image = std::move(rendered.image);
  if (scale > 1) image = scale_nearest(image, scale);
  if (args.flag("--invert")) image = inverted(image);
  write_png(*output, image);
  std::fprintf(status_stream(*output), "%s: glyph %u at %s px, %dx%d, engine %s\n", output->c_str(), glyph, exact_number(size).c_str(), image.width(), image.height(),
              name_of(engine));
  return 0;
}

}  // namespace glyphscan::cli
