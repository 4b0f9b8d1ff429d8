// glyphscan atlas: a character set's glyphs packed into one PNG, with the layout GPU text renderers read.
#include <cstdio>
#include <filesystem>
#include <string>

#include "args.hpp"
#include "commands.hpp"
#include "glyphscan/font/file_io.hpp"
#include "glyphscan/font/png.hpp"
#include "glyphscan/raster/distance.hpp"
#include "glyphscan/raster/utf8.hpp"
#include "glyphscan/text/atlas.hpp"

namespace glyphscan::cli {
namespace {

constexpr OptionSpec kOptions[] = {
    GLYPHSCAN_FONT_OPTIONS,
    {"--chars", "TEXT", "the characters (default: printable ASCII, U+0020 to U+007E)"},
    {"--glyphs", "SEL", "glyph indices besides, as compare takes them (0-99,200)"},
    {"--size", "PX", "pixel size (em height), default 32"},
    {"--mode", "MODE", "gray (default: coverage) or sdf (signed distance fields in FreeType's bytes)", "gray,sdf"},
    {"--spread", "PX", "with --mode sdf: the fields' spread, 2 to 32 (default 8)"},
    {"--padding", "PX", "blank pixels between glyphs and around the edge (default 1)"},
    {"--pot", nullptr, "make the width and height powers of two"},
    {"--max-width", "PX", "the widest and tallest the atlas may be (default 4096)"},
    {"--json", "FILE", "the layout as JSON: each glyph's rectangle, placement and advance, line metrics, kerning"},
    {"--bmfont", "FILE", "the layout as an AngelCode BMFont text file (.fnt)"},
    {"--output,-o", "FILE", "the atlas PNG (required)"},
};

constexpr CommandSpec kSpec = {
    "atlas",
    "Packs the glyphs of a character set (and glyph indices) at one size, as coverage or as signed distance\n"
    "fields, into one PNG, with the layout GPU text renderers read: JSON (docs/atlas.md has the schema) or\n"
    "an AngelCode BMFont file, each with the font's line metrics and the kerning of every pair of the set.",
    "glyphscan atlas [--font F] [--chars TEXT] [--size PX] [--mode gray|sdf] -o atlas.png [--json atlas.json] [--bmfont atlas.fnt]",
    kOptions,
};

}  // namespace

int run_atlas(std::span<const std::string> argv) {
  const std::optional<Args> parsed = parse_command(argv, kSpec);
  if (!parsed) return 0;
  const Args& args = *parsed;
  if (!args.positional.empty()) throw Error("unexpected argument '" + args.positional[0] + "' (see glyphscan atlas --help)");
  const auto output = args.value("--output");
  if (!output) throw Error("an output file is required: -o atlas.png");
  output_format(*output, {OutputFormat::Png});
  AtlasOptions o;
  o.size_px = number_option(args, "--size", 32, kMinPixelSize, 1024);
  o.sdf = args.value("--mode").value_or("gray") == "sdf";
  if (!o.sdf && args.value("--spread")) throw Error("--spread goes with --mode sdf");
  o.spread_px = number_option(args, "--spread", kDefaultSpreadPx, kMinSpreadPx, kMaxSpreadPx);
  o.padding_px = static_cast<int>(integer_option(args, "--padding", 1, 0, 64));
  o.power_of_two = args.flag("--pot");
  o.max_width_px = static_cast<int>(integer_option(args, "--max-width", 4096, 16, 16384));
  o.hinting = parse_hinting(args.value("--hinting").value_or("none"));
  if (const auto chars = args.value("--chars")) {
    const Utf8Result text = decode_utf8(*chars);
    if (text.invalid_count > 0) throw Error("--chars: invalid UTF-8 at byte " + std::to_string(text.first_invalid_offset));
    o.characters = text.text;
  } else if (!args.value("--glyphs")) {
    for (char32_t c = 0x20; c <= 0x7e; ++c) o.characters += c;
  }
  Font font = open_font_option(args);
  if (const auto glyphs = args.value("--glyphs")) o.glyphs = parse_glyphs(*glyphs, font);
  const Atlas atlas = build_atlas(font, o);
  // The layout files name the image as the layout finds it: relative to the layout's own folder when both
  // are in the same one.
  const std::string image_name = std::filesystem::path(*output).filename().string();
  OutputBatch outputs;
  write_png(*output, atlas.image);
  if (const auto json = args.value("--json")) write_text_file(*json, atlas_json(atlas, font, image_name));
  if (const auto fnt = args.value("--bmfont")) write_text_file(*fnt, atlas_bmfont(atlas, font, image_name));
  outputs.commit();
  std::fprintf(status_stream(*output), "%s: %zu glyphs at %s px (%s), %dx%d, %zu kerning pairs\n", output->c_str(), atlas.glyphs.size(),
               exact_number(o.size_px).c_str(), o.sdf ? "distance fields" : "coverage", atlas.image.width(), atlas.image.height(),
               atlas.kerning.size());
  return 0;
}

}  // namespace glyphscan::cli
