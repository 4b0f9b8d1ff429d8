// diff_fonts and the corpus records: a font pair with four known changes reports exactly those; a font
// against itself reports nothing, whatever the font; the records of many fonts resume where they stopped.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "glyphscan/font/file_io.hpp"
#include "glyphscan/text/corpus.hpp"
#include "glyphscan/text/font_diff.hpp"
#include "test_support.hpp"

using namespace glyphscan;

TEST_SUITE_BEGIN("fast-diff");

namespace {

std::string data_path(const char* file) { return std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/data/" + file; }

std::set<std::string> changed_names(const FontDiffReport& r) {
  std::set<std::string> out;
  for (const GlyphDiff& g : r.changed) out.insert(g.new_glyph.name);
  return out;
}

const GlyphDiff& changed_glyph(const FontDiffReport& r, const std::string& name) {
  const auto it = std::find_if(r.changed.begin(), r.changed.end(), [&](const GlyphDiff& g) { return g.new_glyph.name == name; });
  REQUIRE(it != r.changed.end());
  return *it;
}

const GlyphDiff& changed_glyph(const FontDiffReport& r, char32_t codepoint) {
  const auto it = std::find_if(r.changed.begin(), r.changed.end(), [&](const GlyphDiff& g) {
    return std::find(g.new_glyph.codepoints.begin(), g.new_glyph.codepoints.end(), codepoint) != g.new_glyph.codepoints.end();
  });
  REQUIRE(it != r.changed.end());
  return *it;
}

const WordDiff& word(const FontDiffReport& r, const std::u32string& text) {
  const auto it = std::find_if(r.words.begin(), r.words.end(), [&](const WordDiff& w) { return w.text == text; });
  REQUIRE(it != r.words.end());
  return *it;
}

void check_nothing_changed(const FontDiffReport& r) {
  CHECK(r.changed.empty());
  CHECK(r.added.empty());
  CHECK(r.removed.empty());
  CHECK(r.added_codepoints.empty());
  CHECK(r.removed_codepoints.empty());
  CHECK(r.remapped.empty());
  CHECK(r.failed_glyphs == 0);
  for (const WordDiff& w : r.words) CHECK_MESSAGE(!w.changed(), "word changed against itself");
  CHECK_FALSE(r.changed_past_thresholds());
  CHECK(r.worst_levels() == 0);
}

}  // namespace

TEST_CASE("diff of a release with four known changes reports exactly those, and nothing else") {
  Font old_font = Font::open(data_path("diff-old.ttf")), new_font = Font::open(data_path("diff-new.ttf"));
  FontDiffOptions o;
  o.words = {U"AV", U"VA", U"HO", U"OH", U"n", U"AVO"};
  const FontDiffReport r = diff_fonts(old_font, new_font, o);
  CHECK(r.matched_by_name);
  CHECK(r.glyphs_compared == 7);
  CHECK(r.added.empty());
  CHECK(r.removed.empty());
  CHECK(r.added_codepoints.empty());
  CHECK(r.remapped.empty());
  REQUIRE(r.removed_codepoints.size() == 1);
  CHECK(r.removed_codepoints[0] == U'n');  // 3. unmapped
  CHECK(changed_names(r) == std::set<std::string>{"H", "O"});

  const GlyphDiff& h = changed_glyph(r, "H");  // 1. one point moved
  CHECK(h.outline_changed);
  CHECK_FALSE(h.metrics_changed);
  CHECK(h.moved_points == 1);
  CHECK(h.max_move == 120);
  CHECK(h.render_changed);
  for (const DiffStats& s : h.renders) CHECK(s.max_diff > 100);

  const GlyphDiff& oh = changed_glyph(r, "O");  // 2. the advance, and nothing drawn
  CHECK_FALSE(oh.outline_changed);
  CHECK(oh.metrics_changed);
  CHECK(oh.old_shape.advance == 700);
  CHECK(oh.new_shape.advance == 760);
  CHECK_FALSE(oh.render_changed);
  for (const DiffStats& s : oh.renders) CHECK(s.max_diff == 0);

  // 4. the kerning of A V, seen in the words that hold the pair, and only there.
  CHECK(word(r, U"AV").kerning_changes == 1);
  CHECK(word(r, U"AV").render_changed);
  CHECK(word(r, U"AVO").kerning_changes == 1);
  for (const std::u32string& w : {U"AV", U"VA", U"HO", U"OH", U"AVO"}) {
    CHECK(word(r, w).mark_changes == 0);
    CHECK_FALSE(word(r, w).substitution_changed);
  }
  CHECK(word(r, U"VA").kerning_changes == 0);
  CHECK_FALSE(word(r, U"VA").changed());  // no glyph of it changed
  CHECK(word(r, U"HO").kerning_changes == 0);  // H's outline, drawn; O's advance ends the word
  CHECK(word(r, U"HO").render_changed);
  CHECK(word(r, U"OH").render_changed);      // O's advance moves H
  CHECK(word(r, U"n").substitution_changed);  // n is .notdef now
  CHECK(r.changed_past_thresholds());
}

TEST_CASE("a font against itself reports nothing: every glyph, word and script of several fonts") {
  for (const std::string& path : {test::font_path(test::kDejaVu), test::font_path(test::kCantarell), data_path("diff-old.ttf"),
                                  std::string("/usr/share/fonts/truetype/inter-vf/Inter.var.ttf")}) {
    CAPTURE(path);
    Font a = Font::open(path), b = Font::open(path);
    FontDiffOptions o;
    o.sizes = {12, 24};
    const FontDiffReport r = diff_fonts(a, b, o);
    CHECK(r.glyphs_compared == a.num_glyphs());
    if (path.find("diff-old") == std::string::npos) CHECK_FALSE(r.words.empty());  // real fonts get built-in words
    check_nothing_changed(r);
  }
}

TEST_CASE("diff pairs glyphs by code point when a font has no names, and compares instances and hinting modes of one font") {
  {
    Font old_font = Font::open(data_path("diff-old-unnamed.ttf")), new_font = Font::open(data_path("diff-new.ttf"));
    const FontDiffReport r = diff_fonts(old_font, new_font, {});
    CHECK_FALSE(r.matched_by_name);
    CHECK(changed_glyph(r, U'H').moved_points == 1);
    CHECK(changed_glyph(r, U'O').metrics_changed);
    REQUIRE(r.removed_codepoints.size() == 1);
    CHECK(r.removed.size() == 1);  // old n, mapped, with no code point left to pair it by
    CHECK(r.added.size() == 1);    // new n, unmapped
  }
  {
    Font a = Font::open("/usr/share/fonts/truetype/inter-vf/Inter.var.ttf"), b = a.clone();
    a.set_variations("wght=400");
    b.set_variations("wght=400");
    check_nothing_changed(diff_fonts(a, b, {}));
    b.set_variations("wght=700");
    const FontDiffReport r = diff_fonts(a, b, {});
    CHECK(r.added.empty());
    CHECK(r.changed.size() > static_cast<std::size_t>(a.num_glyphs()) / 2);  // a bolder instance: most outlines move
    CHECK(changed_glyph(r, U'H').outline_changed);
  }
  {
    Font a = Font::open(test::font_path(test::kDejaVu)), b = a.clone();
    FontDiffOptions o;
    o.new_hinting = Hinting::Normal;
    const FontDiffReport r = diff_fonts(a, b, o);
    for (const GlyphDiff& g : r.changed) {
      CHECK_FALSE(g.outline_changed);  // the same font units: only the hinted renders differ
      CHECK_FALSE(g.metrics_changed);
    }
    CHECK(r.changed.size() > 1000);
  }
}

TEST_CASE("diff's glyph pictures are the renders it measured, on one canvas") {
  Font a = Font::open(data_path("diff-old.ttf")), b = Font::open(data_path("diff-new.ttf"));
  const FontDiffOptions o;
  const FontDiffReport r = diff_fonts(a, b, o);
  const GlyphDiff& h = changed_glyph(r, "H");
  for (std::size_t k = 0; k < o.sizes.size(); ++k) {
    const DiffPictures p = glyph_pictures(a, b, h.old_glyph.glyph, h.new_glyph.glyph, o.sizes[k], o);
    CHECK(diff_stats(p.old_image, p.new_image).max_diff == h.renders[k].max_diff);
    CHECK(diff_stats(p.old_image, p.new_image).sum_abs == h.renders[k].sum_abs);
  }
}

TEST_CASE("corpus records: one line each, keyed by font, the same for the same font; a bad font is a record, not an exception") {
  CorpusOptions o;
  o.compare.sizes = {12};
  const CorpusFont good{data_path("diff-old.ttf"), ""};
  for (const CorpusCommand c : {CorpusCommand::Compare, CorpusCommand::Lint, CorpusCommand::Info}) {
    const CorpusRecord r = corpus_record(c, good, o);
    CHECK_FALSE(r.error);
    CHECK(std::count(r.json.begin(), r.json.end(), '\n') == 1);
    CHECK(r.json.back() == '\n');
    CHECK(corpus_record_key(r.json) == corpus_font_key(good));
    CHECK(corpus_record(c, good, o).json == r.json);
    CHECK(r.json.find(",\"report\":{") != std::string::npos);
  }
  const std::string junk = (std::filesystem::temp_directory_path() / "glyphscan-test-not-a-font.ttf").string();
  write_text_file(junk, "not a font");
  const CorpusRecord bad = corpus_record(CorpusCommand::Compare, {junk, ""}, o);
  std::filesystem::remove(junk);
  CHECK(bad.error);
  CHECK(corpus_record_status(bad.json).error);
  CHECK(bad.json.find("\"report\":null}") != std::string::npos);
  CHECK(corpus_record_key(bad.json) == corpus_font_key({junk, ""}));
  CHECK_FALSE(corpus_record_key("{\"font\":\"cut off"));  // an interrupted run's last line
  const CorpusRecord pair = corpus_record(CorpusCommand::Diff, {data_path("diff-old.ttf"), data_path("diff-new.ttf")}, o);
  CHECK(pair.failed);
  CHECK(corpus_record_status(pair.json).failed);
  const CorpusRecord added = corpus_record(CorpusCommand::Diff, {"", data_path("diff-new.ttf")}, o);
  CHECK(added.failed);
  CHECK(added.json.find("\"only_in\":\"new\"") != std::string::npos);
}

TEST_CASE("corpus folders: fonts found through subfolders in path order; two folders paired by name") {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / "glyphscan-test-corpus";
  fs::remove_all(root);
  fs::create_directories(root / "old" / "sub");
  fs::create_directories(root / "new" / "sub");
  fs::copy_file(data_path("diff-old.ttf"), root / "old" / "b.ttf");
  fs::copy_file(data_path("diff-old.ttf"), root / "old" / "sub" / "a.TTF");
  fs::copy_file(data_path("diff-new.ttf"), root / "new" / "b.ttf");
  fs::copy_file(data_path("diff-new.ttf"), root / "new" / "c.otf");
  write_text_file((root / "old" / "notes.txt").string(), "not a font");
  const auto fonts = corpus_fonts((root / "old").string());
  REQUIRE(fonts.size() == 2);
  CHECK(fonts[0] == (root / "old").generic_string() + "/b.ttf");
  CHECK(fonts[1] == (root / "old").generic_string() + "/sub/a.TTF");
  write_text_file((root / "list.txt").string(), "# fonts\nold/b.ttf\n\n  new/c.otf\r\n");
  const auto listed = corpus_fonts((root / "list.txt").string());
  REQUIRE(listed.size() == 2);
  CHECK(listed[1] == (root / "new" / "c.otf").generic_string());
  const auto pairs = corpus_pairs((root / "old").string(), (root / "new").string());
  REQUIRE(pairs.size() == 3);  // b both sides, c new only, sub/a.TTF old only
  CHECK(!pairs[0].path.empty());
  CHECK(!pairs[0].new_path.empty());
  CHECK(pairs[1].path.empty());
  CHECK(pairs[2].new_path.empty());
  CHECK_THROWS_WITH_AS(corpus_fonts((root / "missing").string()), doctest::Contains("neither a folder nor a list file"), Error);
  fs::remove_all(root);
}

TEST_CASE("hostile fonts: each against itself reports nothing (glyphs broken alike are counted apart), against another it ends") {
  namespace fs = std::filesystem;
  std::vector<std::string> fonts;
  for (const auto& e : fs::directory_iterator(std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/fuzz/corpus/font")) fonts.push_back(e.path().string());
  std::sort(fonts.begin(), fonts.end());
  REQUIRE(fonts.size() >= 20);
  FontDiffOptions o;
  o.sizes = {8};  // the exact fill of the hostile outlines is what costs: small sizes keep it short
  o.words = {U"AVg"};
  o.word_size_px = 8;
  int broken_alike = 0;
  for (const std::string& path : fonts) {
    CAPTURE(path);
    std::optional<Font> a, b;
    try {
      a.emplace(Font::open(path));
      b.emplace(Font::open(path));
    } catch (const Error&) {
      continue;  // refused when opened, as every command refuses it
    }
    const FontDiffReport same = diff_fonts(*a, *b, o);
    CHECK(same.failed_glyphs == 0);
    CHECK_FALSE(same.changed_past_thresholds());
    broken_alike += same.unloadable_in_both;
    Font other = Font::open(data_path("diff-old.ttf"));
    try {
      (void)diff_fonts(other, *a, o);  // the hostile font as the new release
    } catch (const Error&) {
      // a clean refusal is fine; anything else fails the test
    }
  }
  CHECK(broken_alike > 0);  // the corpus has glyphs no one can load: they must not count as changes
}

TEST_CASE("diff sees mark positioning change apart from kerning: FreeSans against FreeSans Bold") {
  Font regular = Font::open("/usr/share/fonts/truetype/freefont/FreeSans.ttf"), bold = Font::open("/usr/share/fonts/truetype/freefont/FreeSansBold.ttf");
  FontDiffOptions o;
  o.sizes = {12};
  o.words = {U"q\u0323", U"n\u0308"};  // HarfBuzz: dotbelowcomb at (-67, -200) and (-154, -200); the diaeresis is another glyph
  const FontDiffReport r = diff_fonts(regular, bold, o);
  const WordDiff& q = word(r, U"q\u0323");
  CHECK(q.mark_changes == 1);
  CHECK(q.kerning_changes == 0);
  CHECK_FALSE(q.substitution_changed);
  CHECK(word(r, U"n\u0308").substitution_changed);  // dieresiscmb in one, diaeresiscomb in the other
  Font again = Font::open("/usr/share/fonts/truetype/freefont/FreeSans.ttf");
  for (const WordDiff& w : diff_fonts(regular, again, o).words) CHECK_FALSE(w.changed());
}
