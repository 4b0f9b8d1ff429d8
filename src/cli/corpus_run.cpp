// run_corpus: the loop over fonts, the JSON Lines file, resuming, the index page.
#include "corpus_run.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "glyphscan/font/file_io.hpp"
#include "glyphscan/raster/utf8.hpp"
#include "progress.hpp"

namespace glyphscan::cli {
namespace fs = std::filesystem;
namespace {

// The heads of an earlier run's complete records (corpus_record_head), in order, read a line at a time (a
// run's file can hold gigabytes of reports), and their keys into `keys`; a last line cut off by an
// interruption is cut from the file.
std::vector<std::string> earlier_records(const std::string& path, std::set<std::string>& keys) {
  std::vector<std::string> heads;
  std::error_code ec;
  if (!fs::exists(path, ec)) return heads;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("--resume: cannot read '" + path + "'");
  std::uintmax_t kept = 0;
  for (std::string line; std::getline(in, line) && !in.eof();) {  // eof here: the last line has no end
    line += '\n';
    const std::optional<std::string> key = corpus_record_key(line);
    if (!key) throw Error("--resume: '" + path + "' line " + std::to_string(heads.size() + 1) + " is not a glyphscan record");
    keys.insert(*key);
    kept += line.size();
    heads.push_back(corpus_record_head(line));
  }
  in.close();
  if (kept != fs::file_size(path, ec)) {
    fs::resize_file(path, kept, ec);
    if (ec) throw Error("--resume: cannot cut the unfinished last line of '" + path + "': " + ec.message());
  }
  return heads;
}

// A font's page beside the index: INDEX-fonts/NAME-HASH.html, the hash of the font's key keeping two
// fonts of one name apart.
std::pair<std::string, std::string> page_paths(const std::string& index, const std::string& key, const CorpusFont& font) {
  std::uint32_t hash = 2166136261u;  // FNV-1a
  for (const unsigned char c : key) hash = (hash ^ c) * 16777619u;
  std::string name = fs::path(font.path.empty() ? font.new_path : font.path).stem().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  char file[320];
  std::snprintf(file, sizeof file, "%.200s-%08x.html", name.c_str(), hash);
  const fs::path dir_name = fs::path(index).stem().string() + "-fonts";
  return {(fs::path(index).parent_path() / dir_name / file).string(), (dir_name / file).generic_string()};
}

}  // namespace

std::vector<CorpusFont> corpus_option(const Args& args) {
  const auto spec = args.value("--fonts");
  if (!spec) return {};
  refuse_options(args, {"--font", "--font-family", "--face-index", "--variations", "--named-instance", "--instances", "--glyphs", "--json",
                        "--diff-dir", "--index"}, "--fonts (each font is read whole, at its default instance; --jsonl has the records)");
  std::vector<CorpusFont> fonts;
  for (std::string& path : corpus_fonts(*spec)) fonts.push_back({std::move(path), ""});
  return fonts;
}

void refuse_corpus_options(const Args& args) {
  for (const char* o : {"--jsonl", "--resume", "--records"})
    if (args.value(o) || args.flag(o)) throw Error(std::string(o) + " goes with --fonts");
}

int run_corpus(CorpusCommand command, const Args& args, const CorpusOptions& given, std::span<const std::string> argv,
               const std::vector<CorpusFont>& fonts) {
  CorpusOptions options = given;
  options.reports = args.value("--records").value_or("full") == "full";
  const auto jsonl = args.value("--jsonl");
  const auto html = args.value("--html");
  const bool resume = args.flag("--resume");
  if (resume && !jsonl) throw Error("--resume needs --jsonl, the file of the run to resume");
  if (jsonl) check_output_path(*jsonl);
  if (html) {
    check_output_path(*html);
    if (jsonl && same_output(*jsonl, *html)) throw Error("--jsonl and --html name one file");
  }
  std::set<std::string> done;
  std::vector<std::string> records = resume ? earlier_records(*jsonl, done) : std::vector<std::string>{};
  std::FILE* out = nullptr;
  if (jsonl) {
    out = std::fopen(jsonl->c_str(), resume ? "ab" : "wb");
    if (!out) throw Error("--jsonl: cannot write '" + *jsonl + "'");
  }
  const char* name = name_of(kCorpusCommandNames, command);
  int skipped = 0;
  {
    Progress progress(std::string(name) + " fonts");
    for (std::size_t k = 0; k < fonts.size(); ++k) {
      const CorpusFont& font = fonts[k];
      const std::string key = corpus_font_key(font);
      const std::string label = command == CorpusCommand::Diff ? (font.path.empty() ? "(none)" : font.path) + " -> " +
                                                                     (font.new_path.empty() ? "(none)" : font.new_path)
                                                               : font.path;
      if (done.count(key)) {
        ++skipped;
        continue;
      }
      std::string page, link;
      if (html && command != CorpusCommand::Info) {
        std::tie(page, link) = page_paths(*html, key, font);
        std::error_code ec;
        fs::create_directories(fs::path(page).parent_path(), ec);
      }
      const CorpusRecord record = corpus_record(command, font, options, page, link);
      if (out && (std::fputs(record.json.c_str(), out) < 0 || std::fflush(out) != 0)) {
        std::fclose(out);
        throw Error("--jsonl: cannot write '" + *jsonl + "'");
      }
      std::printf("[%zu/%zu] %s: %s\n", k + 1, fonts.size(), printable(label).c_str(),
                  record.error ? "ERROR (see its record)" : record.failed ? "FAILED" : "ok");
      std::fflush(stdout);
      records.push_back(corpus_record_head(record.json));  // the report is in the file; the index needs the head
      progress.update(k + 1, fonts.size());
    }
  }
  if (out) std::fclose(out);
  if (resume) std::printf("%d font%s already in '%s', skipped\n", skipped, skipped == 1 ? "" : "s", printable(*jsonl).c_str());
  int errors = 0, failed = 0;
  for (const std::string& r : records) {
    const CorpusStatus status = corpus_record_status(r);
    errors += status.error;
    failed += status.failed;
  }
  if (html) write_text_file(*html, corpus_index_html(command, records, command_line(name, argv)));
  std::printf("glyphscan %s: %zu font%s, %d failed, %d could not be read or checked%s%s\n", name, fonts.size(), fonts.size() == 1 ? "" : "s",
              failed, errors, jsonl ? "; records in " : "", jsonl ? printable(*jsonl).c_str() : "");
  return errors ? 2 : failed ? 1 : 0;
}

}  // namespace glyphscan::cli
