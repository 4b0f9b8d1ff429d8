#pragma once
// A command over many fonts (--fonts DIR|LIST): one record per font to --jsonl as each font finishes, a
// line per font on stdout and a progress bar over the fonts, --resume to skip the fonts already in the
// file, and with --html an index page of the fonts, worst first, each linking to its own page.
#include <span>
#include <string>
#include <vector>

#include "args.hpp"
#include "glyphscan/text/corpus.hpp"

namespace glyphscan::cli {

// The options every command takes for a run over many fonts, for their option tables.
#define GLYPHSCAN_CORPUS_OPTIONS                                                                                        \
  OptionSpec{"--fonts", "DIR|LIST", "many fonts instead of --font: a folder (searched through its subfolders) or a file listing one path a line"}, \
      OptionSpec{"--jsonl", "FILE", "with --fonts: one JSON record per font, written as each font finishes (docs/corpus.md)"},  \
      OptionSpec{"--resume", nullptr, "with --jsonl: skip the fonts already in the file (after an interrupted run)"},                \
      OptionSpec{"--records", "WHAT", "with --fonts: full (default: each record with its report) or summary (without it: a short line a font)", "full,summary"}

// The fonts of --fonts, as corpus_fonts finds them, refusing the options that name one font.
std::vector<CorpusFont> corpus_option(const Args& args);
// Refuses --jsonl and --resume without --fonts.
void refuse_corpus_options(const Args& args);
// Runs `command` over `fonts`. Exit status: 2 when a font could not be read or checked (its record says
// why; the others still ran), else 1 when a font failed its check, else 0.
int run_corpus(CorpusCommand command, const Args& args, const CorpusOptions& options, std::span<const std::string> argv,
               const std::vector<CorpusFont>& fonts);

}  // namespace glyphscan::cli
