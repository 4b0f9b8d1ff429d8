// The report pages in a real browser: Debian's chromium driven by playwright-core (no browser download).
// node report.test.mjs GLYPHSCAN WORKDIR [CHROMIUM]
// Makes the bundled font's compare report (every glyph, the 8 default sizes, --truth, a threshold) and a lint
// report, opens them from files, and checks what a reader does: the page loads with no console errors; the
// grid has one cell per glyph; search and the size selector work; clicking a cell shows ours | FreeType |
// difference | truth at every size, each picture the size of the glyph's canvas and, pixel for pixel, what
// `glyphscan glyph` makes; flicker changes the picture; lint's cards, markers and filters agree with its
// JSON; diff's page (a fontTools-made release pair) shows each changed glyph and word with old | new |
// difference, its filters and flicker work; a run over many fonts has an index page, worst first, whose links
// open each font's page. Screenshots of each view and the load time go to WORKDIR.
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";

const [exe, work, browserPath = "/usr/bin/chromium"] = process.argv.slice(2);
if (!exe || !work) {
  console.error("usage: node report.test.mjs GLYPHSCAN WORKDIR [CHROMIUM]");
  process.exit(2);
}
fs.rmSync(work, { recursive: true, force: true });
fs.mkdirSync(work, { recursive: true });
const at = (name) => path.join(work, name);
const glyphscan = (...args) => execFileSync(exe, args, { encoding: "utf8", maxBuffer: 1 << 26 });
let failures = 0;
const check = (ok, what) => {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (!ok) failures++;
};

// ---- the reports ----------------------------------------------------------------------------------------
const sizes = [8, 12, 16, 24, 32, 48, 64, 128];
let started = Date.now();
try {
  glyphscan("compare", "--truth", "--max-diff", "100", "--html", at("compare.html"), "--json", at("compare.json"));
} catch (e) {
  if (e.status !== 1) throw e;  // exit 1: glyphs over the threshold, which the page is to mark
}
const made = (Date.now() - started) / 1000;
const report = JSON.parse(fs.readFileSync(at("compare.json"), "utf8"));
const megabytes = fs.statSync(at("compare.html")).size / 1e6;
console.log(`compare --truth --html: ${made.toFixed(1)} s, ${megabytes.toFixed(1)} MB`);
check(megabytes < 20, `the bundled font's whole report is under 20 MB (${megabytes.toFixed(1)} MB)`);
const glyphCount = report.glyphs.length / sizes.length;
const overThreshold = (px) => report.glyphs.filter((g) => g.px === px && g.max_diff > 100).length;
try {
  glyphscan("lint", "--html", at("lint.html"), "--json", at("lint.json"));
} catch (e) {
  if (e.status !== 1) throw e;
}
const lint = JSON.parse(fs.readFileSync(at("lint.json"), "utf8"));
const data = path.join(path.dirname(fileURLToPath(import.meta.url)), "..", "data");
const diffArgs = [path.join(data, "diff-old.ttf"), path.join(data, "diff-new.ttf"), "--text", "AV", "--text", "VA", "--text", "HO", "--text", "n"];
for (const [flag, file] of [["--json", "diff.json"], ["--html", "diff.html"]]) {
  try {
    glyphscan("diff", ...diffArgs, flag, at(file));
  } catch (e) {
    if (e.status !== 1) throw e;  // exit 1: the fonts differ
  }
}
const diff = JSON.parse(fs.readFileSync(at("diff.json"), "utf8"));
fs.mkdirSync(at("library"));
for (const f of ["diff-old.ttf", "diff-new.ttf", "overlap-flag.ttf"]) fs.copyFileSync(path.join(data, f), at(path.join("library", f)));
try {
  glyphscan("lint", "--fonts", at("library"), "--jsonl", at("library.jsonl"), "--html", at("library.html"));
} catch (e) {
  if (e.status !== 1) throw e;  // exit 1: a font with lint errors
}
const libraryRecords = fs.readFileSync(at("library.jsonl"), "utf8").trim().split("\n").map((l) => JSON.parse(l));

const browser = await chromium.launch({ executablePath: browserPath, args: ["--no-sandbox"] });
async function open(file) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  const errors = [];
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(e.message));
  await page.goto("file://" + path.resolve(file));
  await page.waitForSelector("body[data-ready='1']");
  await page.waitForLoadState("load");
  return { page, errors };
}

try {
  // ---- compare: the page, the grid, search, sizes ------------------------------------------------------
  const { page, errors } = await open(at("compare.html"));
  const timing = await page.evaluate(() => {
    const n = performance.getEntriesByType("navigation")[0];
    return { grid: performance.getEntriesByName("grid-built")[0].startTime, loaded: n.loadEventEnd };
  });
  console.log(`load: grid shown at ${timing.grid.toFixed(0)} ms, page loaded at ${timing.loaded.toFixed(0)} ms`);
  fs.writeFileSync(at("load-time.txt"), `grid ${timing.grid.toFixed(0)} ms, load ${timing.loaded.toFixed(0)} ms, ${megabytes.toFixed(1)} MB\n`);
  const cells = await page.locator("#grid .cell").count();
  check(cells === glyphCount && cells === 6253, `the grid has one cell per glyph (${cells} of ${glyphCount})`);
  await page.screenshot({ path: at("report-summary.png") });

  const shown = async () => page.locator("#grid .cell").count();
  await page.fill("#search", "g");
  check(await shown() === 1 && await page.locator("#grid .cell").first().getAttribute("data-index") === "74",
        "search 'g' shows one cell, glyph 74");
  await page.fill("#search", "U+0041");
  check(await shown() === 1 && await page.locator("#grid .cell").first().getAttribute("data-index") === "36",
        "search 'U+0041' shows glyph 36 (A)");
  await page.fill("#search", "Aring");
  const named = await page.locator("#grid .cell").evaluateAll((cs) => cs.map((c) => c.title));
  check(named.length >= 2 && named.every((t) => /aring/i.test(t)), `search 'Aring' shows the glyphs so named (${named.length})`);
  await page.fill("#search", "");

  // The size selector recolours the grid and recounts what is over the threshold.
  const colours = async () => page.locator("#grid .cell").evaluateAll((cs) => cs.slice(0, 400).map((c) => c.style.backgroundColor).join());
  const at16 = await colours();
  check((await page.textContent("#count")).includes(`${overThreshold(16)} over the thresholds at 16 px`), "the count names the glyphs over --max-diff at 16 px");
  await page.selectOption("#size", String(sizes.indexOf(128)));
  check(await colours() !== at16, "choosing 128 px recolours the cells");
  check((await page.textContent("#count")).includes(`${overThreshold(128)} over the thresholds at 128 px`), "and recounts those over the threshold");
  const failing = await page.locator("#grid .cell.fail").count();
  check(failing === overThreshold(128), `failing cells are marked (${failing})`);
  await page.check("#failing");
  check(await shown() === failing, "'failing only' shows just those");
  await page.uncheck("#failing");
  await page.selectOption("#sort", "max");
  const first = Number(await page.locator("#grid .cell").first().getAttribute("data-index"));
  const worst128 = report.sizes.find((s) => s.px === 128).worst_glyph;
  const maxOf = (g, px) => report.glyphs.find((r) => r.index === g && r.px === px).max_diff;
  check(maxOf(first, 128) === maxOf(worst128, 128), `sorted by max, the first cell is a worst glyph at 128 px (${first})`);
  // For the README: the grid at 16 px, worst first.
  await page.selectOption("#size", String(sizes.indexOf(16)));
  await page.evaluate(() => window.scrollTo(0, document.getElementById("size").getBoundingClientRect().top + window.scrollY - 60));
  await page.screenshot({ path: at("report-grid.png") });
  await page.selectOption("#sort", "index");

  // ---- a glyph's detail: four pictures per size, each what glyphscan glyph makes -------------------------
  await page.fill("#search", "g");
  await page.click("#grid .cell");
  await page.waitForSelector("#detail[data-ready='1']");
  const canvases = await page.locator("#detail-rows canvas").evaluateAll((cs) => cs.map((c) => ({
    width: c.width, height: c.height, cssWidth: c.getBoundingClientRect().width,
    pixels: Array.from(c.getContext("2d").getImageData(0, 0, c.width, c.height).data.filter((v, i) => i % 4 === 0)),
  })));
  check(canvases.length === 4 * sizes.length, `the detail view has 4 pictures at each of ${sizes.length} sizes (${canvases.length})`);
  const decode = async (png) => page.evaluate(async (b64) => {
    const bitmap = await createImageBitmap(new Blob([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))], { type: "image/png" }));
    const c = new OffscreenCanvas(bitmap.width, bitmap.height), ctx = c.getContext("2d");
    ctx.drawImage(bitmap, 0, 0);
    return { width: c.width, height: c.height, pixels: Array.from(ctx.getImageData(0, 0, c.width, c.height).data.filter((v, i) => i % 4 === 0)) };
  }, fs.readFileSync(png).toString("base64"));
  let same = true;
  for (const [s, px] of sizes.entries()) {
    for (const [k, engine] of [[0, "ours"], [1, "freetype"], [3, "truth"]]) {
      const file = at(`g-${px}-${engine}.png`);
      glyphscan("glyph", "g", "--size", String(px), "--engine", engine, "-o", file);
      const want = await decode(file), got = canvases[4 * s + k];
      const equal = got.width === want.width && got.height === want.height && got.pixels.every((v, i) => v === 255 - want.pixels[i]);
      if (!equal) console.log(`  g at ${px} px, ${engine}: ${got.width}x${got.height} in the page, ${want.width}x${want.height} from glyphscan glyph`);
      same &&= equal;
    }
    const scale = canvases[4 * s].cssWidth / canvases[4 * s].width;
    same &&= Number.isInteger(scale) && scale >= 1;
  }
  check(same, "each picture is glyphscan glyph's ours, FreeType or truth, pixel for pixel, enlarged a whole number of times");
  const outlinePoints = await page.locator("#detail-rows svg circle.on").count();
  check(outlinePoints > 0, `the outline's points are drawn over the pictures (${outlinePoints})`);
  await page.screenshot({ path: at("report-detail.png") });
  // Point numbers: FreeType's indices, one per point of the outline drawn over the first picture.
  await page.check("#show-numbers");
  const numbered = await page.locator("#detail-rows .picture svg").first().evaluate((svg) => ({
    labels: svg.querySelectorAll(".numbers text").length, points: svg.querySelectorAll(".outline circle.on, .outline circle.off").length,
    shown: getComputedStyle(svg.querySelector(".numbers")).display !== "none" }));
  check(numbered.shown && numbered.labels === numbered.points && numbered.points > 0,
        `point numbers label every point of the outline (${numbered.labels} of ${numbered.points})`);
  await page.uncheck("#show-numbers");

  // Flicker: the first picture becomes FreeType's, then ours again.
  const firstPicture = () => page.locator("#detail-rows canvas").first().evaluate((c) =>
    Array.from(c.getContext("2d").getImageData(0, 0, c.width, c.height).data).join());
  const before = await firstPicture();
  await page.click("#flicker");
  check(await page.getAttribute("#detail", "data-showing") === "freetype" && await firstPicture() !== before,
        "flicker shows FreeType's picture in ours' place");
  await page.waitForFunction(() => document.getElementById("detail").dataset.showing === "ours");
  check(await firstPicture() === before, "and then ours again");
  await page.click("#flicker");
  await page.keyboard.press("Escape");
  check(await page.locator("#detail").isHidden(), "Escape closes the detail view");
  check(errors.length === 0, `no console errors on the compare page${errors.length ? ": " + errors.join("; ") : ""}`);
  await page.close();

  // ---- a link to a glyph opens it -------------------------------------------------------------------------
  const linked = await browser.newPage();
  await linked.goto("file://" + path.resolve(at("compare.html")) + "#glyph=36");
  await linked.waitForSelector("#detail[data-ready='1']");
  check(await linked.getAttribute("#detail", "data-glyph") === "36", "#glyph=36 opens glyph 36");
  await linked.close();

  // ---- lint ------------------------------------------------------------------------------------------------
  const l = await open(at("lint.html"));
  const withIssues = new Set(lint.issues.map((i) => i.glyph)).size;
  const count = await l.page.textContent("#count");
  check(count.startsWith(`${withIssues} glyphs with ${lint.issues.length} issues`), `lint: ${count}`);
  const cards = await l.page.locator(".card").evaluateAll((cs) => cs.map((c) => ({
    spots: c.querySelectorAll("svg .spot").length, items: c.querySelectorAll("li").length, index: Number(c.dataset.index) })));
  check(cards.length === Math.min(120, withIssues), `the first ${cards.length} cards are drawn`);
  check(cards.every((c) => c.spots === c.items && c.items === lint.issues.filter((i) => i.glyph === c.index).length),
        "each card marks every issue of its glyph on the drawing");
  await l.page.screenshot({ path: at("report-lint.png") });
  await l.page.uncheck("input[data-filter=severity][value=info]");
  const warnings = lint.issues.filter((i) => i.severity !== "info");
  check((await l.page.textContent("#count")).startsWith(`${new Set(warnings.map((i) => i.glyph)).size} glyphs with ${warnings.length} issues`),
        "unchecking info leaves the errors and warnings");
  await l.page.click("#no-checks");
  await l.page.check("input[data-filter=check][value=kink]");
  const kinks = warnings.filter((i) => i.check === "kink");
  check(await l.page.locator(".card li").evaluateAll((li) => li.every((e) => e.dataset.check === "kink" && e.dataset.severity !== "info")) &&
        (await l.page.textContent("#count")).startsWith(`${new Set(kinks.map((i) => i.glyph)).size} glyphs with ${kinks.length} issues`),
        "one check alone shows only its issues");
  await l.page.click("#all-checks");
  await l.page.check("input[data-filter=severity][value=info]");
  await l.page.fill("#search", "a");
  const found = await l.page.locator(".card").evaluateAll((cs) => cs.map((c) => c.dataset.index));
  check(found.length === 1 && found[0] === "68", `search 'a' leaves the card of glyph 68 (${found})`);
  check(l.errors.length === 0, `no console errors on the lint page${l.errors.length ? ": " + l.errors.join("; ") : ""}`);

  // ---- diff ------------------------------------------------------------------------------------------------
  const d = await open(at("diff.html"));
  const cardNames = async () => d.page.locator("#cards .card").evaluateAll((cs) => cs.map((c) => c.dataset.glyph));
  check(JSON.stringify(await cardNames()) === JSON.stringify(diff.glyphs.map((g) => g.name)),
        `diff: one card per changed glyph, most changed first (${await cardNames()})`);
  const pictureSizes = await d.page.locator("#cards .card").first().locator("img").evaluateAll((imgs) => imgs.map((i) => [i.naturalWidth, i.naturalHeight]));
  check(pictureSizes.length === 3 && pictureSizes.every((p) => p[0] === pictureSizes[0][0] && p[1] === pictureSizes[0][1] && p[0] > 0),
        "diff: old, new and difference, one canvas each of the same size");
  await d.page.screenshot({ path: at("report-diff.png"), fullPage: true });
  await d.page.uncheck("input[data-filter=kind][value=outline]");
  await d.page.uncheck("input[data-filter=kind][value=render]");
  check(JSON.stringify(await cardNames()) === JSON.stringify(["O"]), "diff: metrics alone leaves the glyph whose advance changed");
  await d.page.check("input[data-filter=kind][value=outline]");
  await d.page.check("input[data-filter=kind][value=render]");
  const oldSrc = () => d.page.locator("#cards .card img").first().getAttribute("src");
  const firstSrc = await oldSrc();
  await d.page.check("#flicker");
  await d.page.waitForFunction((src) => document.querySelector("#cards .card img").getAttribute("src") !== src, firstSrc, { timeout: 3000 })
    .then(() => check(true, "diff: flicker shows the new glyph in the old one's place"), () => check(false, "diff: flicker changes the picture"));
  await d.page.uncheck("#flicker");
  const changedWords = diff.words.filter((w) => w.changes.length).map((w) => w.text);
  const wordCards = await d.page.locator("#words .card").evaluateAll((cs) => cs.map((c) => c.dataset.word));
  check(JSON.stringify(wordCards) === JSON.stringify(changedWords), `diff: the changed words, each drawn (${wordCards})`);
  check((await d.page.locator("#words .card[data-word=AV] .badge.kerning").count()) === 1, "diff: AV is marked as a kerning change");
  await d.page.uncheck("#changed-words");
  check((await d.page.locator("#words .card").count()) === diff.words.length, "diff: every word when asked");
  check(d.errors.length === 0, `no console errors on the diff page${d.errors.length ? ": " + d.errors.join("; ") : ""}`);

  // ---- the index of a run over many fonts -------------------------------------------------------------------
  const x = await open(at("library.html"));
  const rows = await x.page.locator("#fonts tbody tr").evaluateAll((trs) => trs.map((t) => t.dataset.font));
  const worst = libraryRecords.slice().sort((a, b) => (b.failed - a.failed) || (b.score - a.score))[0].font;
  check(rows.length === libraryRecords.length && rows[0] === worst, `index: one row per font, the worst first (${rows[0]})`);
  await x.page.screenshot({ path: at("report-index.png") });
  await x.page.click("#fonts tbody tr:first-child a");
  await x.page.waitForSelector("body[data-ready='1']");
  check((await x.page.locator(".card").count()) > 0 && x.page.url().includes("library-fonts/"), "index: a font's link opens its lint page");
  check(x.errors.length === 0, `no console errors on the index page${x.errors.length ? ": " + x.errors.join("; ") : ""}`);
} finally {
  await browser.close();
}
console.log(failures ? `${failures} check(s) failed` : "all checks passed");
process.exit(failures ? 1 : 0);
