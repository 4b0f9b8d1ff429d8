#pragma once
// A small, strict command-line parser shared by every subcommand: each command declares its options
// (name, value or flag, help line), gets --help for free, and any unknown option or malformed value is a
// usage error (exit status 2) whose message names the option and the value.
#include <cstdio>
#include <functional>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "glyphscan/font/font.hpp"
#include "glyphscan/font/freetype.hpp"
#include "glyphscan/font/json.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/flatten.hpp"
#include "glyphscan/raster/geometry.hpp"
#include "glyphscan/raster/image.hpp"

namespace glyphscan::cli {

struct OptionSpec {
  const char* name;        // "--size"; a short alias may follow after a comma: "--output,-o"
  const char* value_name;  // nullptr for a flag
  const char* help;
  // For an option with a fixed set of values, those values ("none,light,normal"): any other is refused
  // with exit status 2 when the command line is read, on every command that takes the option.
  const char* choices = nullptr;
};

struct CommandSpec {
  const char* name;
  const char* summary;
  const char* usage;
  std::span<const OptionSpec> options;
};

class Args {
 public:
  std::vector<std::string> positional;

  bool flag(const std::string& name) const;
  std::optional<std::string> value(const std::string& name) const;  // the last one given
  std::vector<std::string> values(const std::string& name) const;  // every one, in order
  bool help = false;

 private:
  friend Args parse_args(std::span<const std::string>, const CommandSpec&);
  std::vector<std::pair<std::string, std::string>> given_;  // canonical name, value ("" for flags)
};

Args parse_args(std::span<const std::string> argv, const CommandSpec& spec);
// parse_args, and for --help the help text on stdout and no Args (the command then returns 0).
std::optional<Args> parse_command(std::span<const std::string> argv, const CommandSpec& spec);
std::string help_text(const CommandSpec& spec);

// Typed values; each throws Error naming the option and the text.
double parse_number(const std::string& option, const std::string& text, double min, double max);
long parse_integer(const std::string& option, const std::string& text, long min, long max);
std::pair<int, int> parse_dimensions(const std::string& option, const std::string& text);  // "WxH"
Vec2 parse_point(const std::string& option, const std::string& text);                      // "X,Y"
Hinting parse_hinting(const std::string& text);
// The option's value parsed, or `fallback` when it is not given.
double number_option(const Args& args, const std::string& name, double fallback, double min, double max);
long integer_option(const Args& args, const std::string& name, long fallback, long min, long max);

// "8,12,16": each a number in [min, max].
std::vector<double> parse_number_list(const std::string& option, const std::string& text, double min, double max);
// --fill auto|nonzero|evenodd (auto: nullopt, the outline's own rule).
std::optional<FillRule> parse_fill(const std::string& text);
// --jobs N: threads, 1 to kMaxJobs, default all cores.
int jobs_option(const Args& args);
// --flatten exact|chords|freetype with --tolerance.
Flattening flattening_option(const Args& args);

// One font as the user names it: PATH or PATH:INDEX (--face-index, when given, for a PATH alone).
Font open_font_spec(const Args& args, const std::string& spec, FontNeeds needs = FontNeeds::Outlines);
// The --font (or --font-family) and --face-index every font-reading command takes, the bundled font when no --font, at
// the instance --named-instance and --variations name.
Font open_font_option(const Args& args, FontNeeds needs = FontNeeds::Outlines);
// --named-instance N, then --variations AXES over it, on a variable font.
void apply_instance_options(const Args& args, Font& font);
// --instances all|AXES;AXES...: the instances of a variable font to run one after another, each reported
// apart ("all": every named instance; AXES as --variations takes them). One entry, the font as opened
// (with --variations and --named-instance), when it is not given. apply_instance sets one on the font.
struct InstanceChoice {
  int named = 0;           // a named instance, 1-based; 0 for none
  std::string variations;  // or axes
};
std::vector<InstanceChoice> instances_option(const Args& args, const Font& font);
void apply_instance(Font& font, const InstanceChoice& instance);
// Runs `one` at each instance of --instances (once without it), each headed "== instance LABEL" when
// there are several; `one` adds its JSON object to the writer it is given, and the document (a list under
// "instances" when there are several) goes to --json. Returns whether any run found failures.
bool run_instances(const Args& args, Font& font, const std::function<bool(std::size_t index, JsonWriter& json)>& one);
// Refuses any of `options` that was given: "OPTION does not go with WHAT".
void refuse_options(const Args& args, std::initializer_list<const char*> options, const char* what);
// --engine ours|freetype|truth (default ours).
Engine engine_option(const Args& args);
// Refuses the options the engine does not take: --freetype-overlap but with freetype, --flatten and
// --tolerance but with ours.
void check_engine_options(const Args& args, Engine engine);
// --freetype-overlap auto|off|force.
FreeTypeOverlap freetype_overlap_option(const Args& args);
// The glyph named by a positional CHAR (one code point) or by --index N; throws naming the value.
unsigned glyph_option(const Args& args, const Font& font);

// What an output's file name asks for, by its extension (any case); "-" is PNG on standard output, and a
// device or a pipe takes the first of the formats the command writes.
// Throws Error naming the path and the formats the command writes when the extension names none of them.
enum class OutputFormat { Png, Svg, Json, Text, Pfm, Npy };
OutputFormat output_format(const std::string& path, std::initializer_list<OutputFormat> writes);
// No silent blank or cut picture: one warning on stderr when `box` (pixels, y down; `what` names it: "the
// glyph's box") lies partly or wholly outside a width x height canvas; nothing for an empty box.
void warn_outside_canvas(const char* command, const char* what, const Rect& box, int width, int height);
// The command as a shell would take it back ("glyphscan compare --sizes 8,16 --html 'my report.html'"), for
// the report pages' headers.
std::string command_line(const char* command, std::span<const std::string> argv);
// The file of instance `index` when a command runs over several (--instances): "report.html" ->
// "report-instance-2.html"; `path` itself for a single run.
std::string instance_path(const std::string& path, std::size_t index, bool several);
// Where a command's one-line report goes: standard error when the output itself goes to standard output.
std::FILE* status_stream(const std::string& output);
// "glyphscan COMMAND: wrote F, G" for the files an OutputBatch committed (the first few, and how many more),
// on standard error when the JSON went to standard output.
void report_written(const char* command, const Args& args, const std::vector<std::string>& written);
// --glyphs, as compare and lint take it: "all" (an empty list), index ranges ("0-99,200"), or text (its
// characters' glyphs, each once; "text:" forces text). Throws Error naming the value.
std::vector<unsigned> parse_glyphs(const std::string& selection, const Font& font);

// Options shared by the font-reading commands, for their option tables.
#define GLYPHSCAN_FONT_OPTIONS                                                                 \
  OptionSpec{"--font", "PATH[:INDEX]", "font file, and its face in a collection (default: the bundled DejaVu Sans)"},                \
      OptionSpec{"--font-family", "NAME", "a font through fontconfig instead: \"DejaVu Sans:bold\", sans-serif, monospace"}, \
      OptionSpec{"--face-index", "N", "face in a collection (default 0)"},                     \
      OptionSpec{"--variations", "AXES", "a variable font's instance by axes: \"wght=700,wdth=80\""},          \
      OptionSpec{"--named-instance", "N", "a variable font's named instance (1-based)"},       \
      OptionSpec{"--hinting", "MODE", "none (default), light or normal: FreeType's hinted outline", "none,light,normal"}

#define GLYPHSCAN_INSTANCES_OPTION                                                                        \
  OptionSpec {                                                                                           \
    "--instances", "LIST", "run once per instance, each reported apart: all (every named instance) or " \
                           "axes separated by ';': \"wght=100;wght=400;wght=900\""                        \
  }

#define GLYPHSCAN_FREETYPE_OVERLAP_OPTION                                                                          \
  OptionSpec {                                                                                                    \
    "--freetype-overlap", "MODE",                                                                                 \
        "FreeType where contours overlap: auto (default: 4x4 oversampling for glyphs flagged as overlapping, as " \
        "FT_Render_Glyph does), off (FT_Outline_Render, never) or force (always)", "auto,off,force"               \
  }

#define GLYPHSCAN_FLATTEN_OPTIONS                                                                       \
  OptionSpec{"--flatten", "MODE", "exact (default: area-balanced polygon), chords (vertices on the curve) or freetype", "exact,chords,freetype"}, \
      OptionSpec{"--tolerance", "PX", "largest distance between curve and polygon, exact and chords (default 0.1)"}

}  // namespace glyphscan::cli
