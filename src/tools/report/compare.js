// The compare --html page's script: builds the page from GS.data (report.js) in page.html's compare.html body.
"use strict";
(() => {
const D = GS.data, el = GS.el;
const started = performance.now();
const sizes = D.sizes, truth = D.truth;
// stats[glyph][size] = [max, mean, psnr, ours-truth max, mean, FreeType-truth max, mean, overlapping, phase] or an error.
const metrics = [
  { name: "ours \u2194 FreeType", max: 0, mean: 1 },
  ...(truth ? [{ name: "ours \u2194 truth", max: 3, mean: 4 }, { name: "FreeType \u2194 truth", max: 5, mean: 6 }] : []),
];
const fails = (s) => Array.isArray(s) && ((D.max_diff !== null && s[0] > D.max_diff) || (D.mean_diff !== null && s[1] > D.mean_diff));

// ---- the run -------------------------------------------------------------------------------------------
const run = document.getElementById("run");
const fields = [
  ["font", D.font], ["instance", D.instance], ["format", `${D.format}, ${D.units_per_em} units per em`],
  ["glyphs", String(D.glyphs.length)], ["sizes", sizes.join(", ") + " px"], ["phases", String(D.phases)],
  ["flattening", D.flatten], ["hinting", D.hinting], ["fill rule", D.fill], ["FreeType overlap", D.freetype_overlap],
  ["truth", truth ? `exact coverage (chords to ${D.truth_tolerance_px} px)` : "not measured (--truth)"],
  ["thresholds", [D.max_diff !== null ? `--max-diff ${D.max_diff}` : "", D.mean_diff !== null ? `--mean-diff ${D.mean_diff}` : ""].filter(Boolean).join(", ") || "none"],
  ["command", el("code", {}, D.command)],
];
for (const [k, v] of fields) run.append(el("dt", {}, k), el("dd", {}, v));

// ---- per size: the table and the charts -------------------------------------------------------------------
const summary = document.getElementById("summary");
const head = ["px", "glyphs", "max", "mean", "within 2", "worst glyph", "overlapping"];
if (truth) head.push("ours\u2194truth max", "mean", "FreeType\u2194truth max", "mean");
summary.append(el("tr", {}, ...head.map((h, i) => el("th", { class: i === 5 ? "left" : null }, h))));
const position = new Map(D.glyphs.map((g, i) => [g[0], i]));
for (const s of D.summary) {
  const worst = position.get(s.worst_glyph);
  const cells = [s.px, s.glyphs, s.max, s.mean.toFixed(3), s.within2.toFixed(2) + "%",
    el("button", { class: "link", onclick: () => openDetail(worst) }, GS.label(D.glyphs[worst])), s.overlapping];
  if (truth) cells.push(s.ours_truth_max, s.ours_truth_mean.toFixed(3), s.ft_truth_max, s.ft_truth_mean.toFixed(3));
  summary.append(el("tr", {}, ...cells.map((c, i) => el("td", { class: i === 5 ? "left" : null }, c))));
}

// Difference against pixel size (log scale), one line per pair of engines.
function chart(title, key) {
  const series = [{ name: "ours \u2194 FreeType", color: "#2458c6", values: D.summary.map((s) => s[key]) }];
  if (truth) {
    series.push({ name: "ours \u2194 truth", color: "#2e7d32", values: D.summary.map((s) => s["ours_truth_" + key]) });
    series.push({ name: "FreeType \u2194 truth", color: "#d84315", dash: "6 4", values: D.summary.map((s) => s["ft_truth_" + key]) });
  }
  const W = 420, L = 44, R = 12, T = 24, B = 38, H = 236 + 16 * series.length, plotBottom = H - B - 16 * series.length;
  // Ticks at 1, 2 or 5 times a power of ten, four or five of them.
  const peak = Math.max(1e-9, ...series.flatMap((s) => s.values));
  const step = [1, 2, 5].map((m) => m * 10 ** Math.floor(Math.log10(peak / 4))).find((t) => peak / t <= 5) || 10 ** Math.ceil(Math.log10(peak / 4));
  const top = Math.ceil(peak / step) * step;
  const lx = sizes.map(Math.log2), x0 = Math.min(...lx), x1 = Math.max(...lx);
  const X = (px) => L + (x1 > x0 ? (Math.log2(px) - x0) / (x1 - x0) : 0.5) * (W - L - R);
  const Y = (v) => plotBottom - (v / top) * (plotBottom - T);
  const svg = GS.svg("svg", { class: "chart", width: W, height: H, viewBox: `0 0 ${W} ${H}`, role: "img", "aria-label": title });
  const text = (x, y, s, anchor = "middle") => { const t = GS.svg("text", { x, y, "text-anchor": anchor }); t.textContent = s; return t; };
  svg.append(text(L, 14, title, "start"));
  for (let v = 0; v <= top + step / 2; v += step)
    svg.append(GS.svg("line", { x1: L, x2: W - R, y1: Y(v), y2: Y(v), class: "gridline" }), text(L - 6, Y(v) + 4, +v.toPrecision(6), "end"));
  for (const px of sizes) svg.append(text(X(px), plotBottom + 16, px));
  svg.append(text((L + W - R) / 2, plotBottom + 32, "pixel size (px, log scale)"));
  svg.append(GS.svg("line", { x1: L, x2: L, y1: T, y2: plotBottom, class: "axis" }), GS.svg("line", { x1: L, x2: W - R, y1: plotBottom, y2: plotBottom, class: "axis" }));
  series.forEach((s, k) => {
    const points = s.values.map((v, i) => `${X(sizes[i])},${Y(v)}`).join(" ");
    svg.append(GS.svg("polyline", { points, fill: "none", stroke: s.color, "stroke-width": 2, "stroke-dasharray": s.dash || "none" }));
    s.values.forEach((v, i) => svg.append(GS.svg("circle", { cx: X(sizes[i]), cy: Y(v), r: 3, fill: s.color })));
    const ly = plotBottom + 48 + 16 * k;
    svg.append(GS.svg("line", { x1: L, x2: L + 18, y1: ly - 4, y2: ly - 4, stroke: s.color, "stroke-width": 2, "stroke-dasharray": s.dash || "none" }),
      text(L + 24, ly, s.name, "start"));
  });
  return svg;
}
document.getElementById("charts").append(chart("max difference (levels of 255)", "max"), chart("mean difference over inked pixels", "mean"));

// ---- the grid -----------------------------------------------------------------------------------------------
const sizeSelect = document.getElementById("size"), metricSelect = document.getElementById("metric");
const sortSelect = document.getElementById("sort"), search = document.getElementById("search");
const failingOnly = document.getElementById("failing"), overlappingOnly = document.getElementById("overlapping");
sizes.forEach((px, i) => sizeSelect.append(el("option", { value: i }, px + " px")));
sizeSelect.value = String(Math.max(0, sizes.indexOf(16)));  // 16 px when it was compared
metrics.forEach((m, i) => metricSelect.append(el("option", { value: i }, m.name)));
// Colour by the worst difference, in bands a reader can tell apart.
const bands = [[0, "#ffffff", "0"], [1, "#e8f5e9", "1"], [2, "#fff59d", "2"], [8, "#ffcc80", "3\u20138"], [32, "#ff8a65", "9\u201332"], [64, "#e53935", "33\u201364"], [255, "#8e0000", "65+"]];
const bandOf = (v) => bands.find(([top]) => v <= top) || bands[bands.length - 1];
const legend = document.getElementById("legend");
legend.append("max:");
for (const [, color, name] of bands) legend.append(el("span", { class: "swatch", style: `background:${color}` }), name);
legend.append(el("span", { class: "swatch", style: "background:repeating-linear-gradient(45deg,#eee,#eee 3px,#ddd 3px,#ddd 6px)" }), "not loaded");
const atlas = document.createElement("style");
const atlasUrl = URL.createObjectURL(new Blob([GS.scriptBytes(document.getElementById("thumbnails").textContent)], { type: "image/png" }));
atlas.textContent = `.cell .thumb { background-image: url(${atlasUrl}); }`;
document.head.append(atlas);

const grid = document.getElementById("grid");
const cells = D.glyphs.map((g, i) => {
  const u = g[2];
  const caption = u >= 0 && GS.visible(u) ? String.fromCodePoint(u) : g[1] || String(g[0]);
  const cell = el("div", { class: "cell", role: "listitem", tabindex: 0, "data-index": g[0], "data-position": i },
    el("div", { class: "thumb", style: `background-position:-${(i % D.thumb.columns) * D.thumb.cell}px -${Math.floor(i / D.thumb.columns) * D.thumb.cell}px` }),
    el("div", { class: "caption" }, caption));
  return cell;
});
grid.addEventListener("click", (e) => { const c = e.target.closest(".cell"); if (c) openDetail(Number(c.dataset.position)); });
grid.addEventListener("keydown", (e) => { const c = e.target.closest(".cell"); if (c && e.key === "Enter") openDetail(Number(c.dataset.position)); });
let order = [];  // positions shown, in the grid's order
function refresh() {
  const s = Number(sizeSelect.value), m = metrics[Number(metricSelect.value)], match = GS.matcher(search.value);
  D.glyphs.forEach((g, i) => {
    const st = D.stats[i][s], cell = cells[i], ok = Array.isArray(st);
    const v = ok ? st[m.max] : 0;
    cell.style.backgroundColor = ok ? bandOf(v)[1] : "";
    cell.classList.toggle("failed", !ok);
    cell.classList.toggle("fail", fails(st));
    cell.classList.toggle("overlap", ok && st[7] === 1);
    cell.title = GS.label(g) + (ok ? `\n${sizes[s]} px, ${m.name}: max ${v}, mean ${st[m.mean].toFixed(3)}` +
      (m.max === 0 ? `, PSNR ${st[2] === null ? "\u221e" : st[2].toFixed(1)} dB` : "") : "\n" + st);
  });
  const key = { index: () => 0, max: (st) => -st[m.max], mean: (st) => -st[m.mean], psnr: (st) => (m.max === 0 ? (st[2] === null ? Infinity : st[2]) : -st[m.mean]) }[sortSelect.value];
  order = D.glyphs.map((g, i) => i).filter((i) => {
    const st = D.stats[i][s];
    return match(D.glyphs[i]) && (!failingOnly.checked || fails(st)) && (!overlappingOnly.checked || (Array.isArray(st) && st[7] === 1));
  });
  const value = (i) => (Array.isArray(D.stats[i][s]) ? key(D.stats[i][s]) : Infinity);
  if (sortSelect.value !== "index") order.sort((a, b) => value(a) - value(b) || a - b);
  grid.replaceChildren(...order.map((i) => cells[i]));
  const failing = D.stats.filter((row) => fails(row[s])).length;
  document.getElementById("count").textContent = `${order.length} of ${D.glyphs.length} glyphs shown` +
    (D.max_diff !== null || D.mean_diff !== null ? `; ${failing} over the thresholds at ${sizes[s]} px` : "");
}
for (const c of [sizeSelect, metricSelect, sortSelect, failingOnly, overlappingOnly]) c.addEventListener("change", refresh);
search.addEventListener("input", refresh);
refresh();
performance.mark("grid-built");

// ---- a glyph's detail: ours | FreeType | difference | truth at every size ---------------------------------
const detail = document.getElementById("detail"), rows = document.getElementById("detail-rows");
let current = -1, flickerTimer = null, showingFreeType = false, shown = [];
const ink = (values) => (k) => [255 - values[k], 255 - values[k], 255 - values[k]];  // dark on white
const parsed = new Promise((done) => window.addEventListener("DOMContentLoaded", done));  // the chunks follow this script
// The difference's colours, as diff pictures have them: red where ours has more ink, blue where FreeType has.
const heat = (d) => {
  if (d === 0) return [255, 255, 255];
  const fade = 255 - Math.min(255, 40 + 6 * Math.abs(d));
  return d > 0 ? [255, fade, fade] : [fade, fade, 255];
};
function paint(canvas, w, h, colour) {
  const ctx = canvas.getContext("2d"), image = ctx.createImageData(w, h);
  for (let i = 0; i < w * h; i++) {
    const [r, g, b] = colour(i);
    image.data.set([r, g, b, 255], 4 * i);
  }
  ctx.putImageData(image, 0, 0);
}
function picture(record, scale, colour, caption, outline, ratio) {
  const { width: w, height: h } = record;
  const canvas = el("canvas", { width: w, height: h, style: `width:${w * scale}px;height:${h * scale}px` });
  paint(canvas, w, h, colour);
  const svg = GS.svg("svg", { width: w * scale, height: h * scale, viewBox: `0 0 ${w} ${h}` });
  if (scale >= 6) {
    let d = "";
    for (let x = 0; x <= w; x++) d += `M${x} 0V${h}`;
    for (let y = 0; y <= h; y++) d += `M0 ${y}H${w}`;
    svg.append(GS.svg("path", { d, class: "pixelgrid", "stroke-width": 1 / scale }));
  }
  if (outline) {
    const at = (p) => [(p[0] * ratio + record.x64) / 64, (p[1] * ratio + record.y64) / 64];
    // The baseline and the pen's vertical, as inspect draws them, then the outline and its points.
    const pen = [record.x64 / 64, record.y64 / 64], metrics = GS.svg("g", { class: "metrics" });
    metrics.append(GS.svg("line", { x1: 0, x2: w, y1: pen[1], y2: pen[1] }), GS.svg("line", { x1: pen[0], x2: pen[0], y1: 0, y2: h }));
    svg.append(metrics, GS.drawOutline(outline, at, Math.min(0.5, 2.5 / scale), false));
    // FreeType's point indices (contour after contour), shown with "point numbers".
    const numbers = GS.svg("g", { class: "numbers", "font-size": 10 / scale });
    let index = 0;
    for (const contour of outline)
      for (const p of contour) {
        const [x, y] = at(p), label = GS.svg("text", { x: x + 3 / scale, y: y - 3 / scale });
        label.textContent = index++;
        numbers.append(label);
      }
    svg.append(numbers);
  }
  return el("figure", {}, el("div", { class: "picture" }, canvas, svg), el("figcaption", {}, caption));
}
async function openDetail(i) {
  current = i;
  const g = D.glyphs[i];
  document.getElementById("detail-title").textContent = "glyph " + GS.label(g);
  detail.hidden = false;
  detail.dataset.glyph = g[0];
  history.replaceState(null, "", "#glyph=" + g[0]);
  await parsed;
  const chunk = Math.floor(i / D.chunk_glyphs);
  const inChunk = Math.min(D.chunk_glyphs, D.glyphs.length - chunk * D.chunk_glyphs);
  const records = (await GS.chunk(chunk, inChunk, sizes.length, truth))[i % D.chunk_glyphs];
  // An unhinted outline is kept once, at one size, and scaled to the others.
  const shared = records.findIndex((r) => r && r.contours);
  if (current !== i) return;
  stopFlicker();
  const columns = truth ? 5 : 4;
  rows.style.gridTemplateColumns = `max-content repeat(${columns - 1}, max-content)`;
  rows.replaceChildren();
  shown = [];
  sizes.forEach((px, s) => {
    const st = D.stats[i][s], r = records[s];
    const label = el("div", { class: "rowlabel" }, el("strong", {}, px + " px"));
    if (!Array.isArray(st) || !r) {
      rows.append(label, el("div", { style: `grid-column: span ${columns - 1}` }, "not loaded: " + st));
      return;
    }
    label.append(el("div", { class: "stats" }, `max ${st[0]}, mean ${st[1].toFixed(3)}`, el("br"),
      `PSNR ${st[2] === null ? "\u221e" : st[2].toFixed(1)} dB`, el("br"), D.phases > 1 ? `phase ${st[8]}/${D.phases}` : "",
      truth ? el("div", {}, `ours\u2194truth ${st[3]} / ${st[4].toFixed(2)}`) : null,
      truth ? el("div", {}, `FreeType\u2194truth ${st[5]} / ${st[6].toFixed(2)}`) : null,
      st[7] ? el("div", {}, "overlapping contours") : null, fails(st) ? el("span", { class: "badge fail" }, "over threshold") : null));
    const scale = Math.max(1, Math.min(24, Math.floor(200 / Math.max(r.width, r.height))));
    const contours = r.contours || (shared >= 0 ? records[shared].contours : []);
    const ratio = r.contours ? 1 : px / sizes[shared];
    const ours = picture(r, scale, ink(r.ours), "ours", contours, ratio);
    rows.append(label, ours, picture(r, scale, ink(r.freetype), "FreeType", contours, ratio),
      picture(r, scale, (k) => heat(r.ours[k] - r.freetype[k]), "difference: red ours, blue FreeType", null));
    if (truth) rows.append(picture(r, scale, ink(r.truth), "exact truth", contours, ratio));
    shown.push({ record: r, figure: ours });
  });
  document.getElementById("detail-info").textContent =
    `${sizes.length} sizes; pictures ${truth ? "ours, FreeType, their difference and the exact truth" : "ours, FreeType and their difference"}, ` +
    `enlarged with a pixel grid, at the glyph's worst phase; over them the outline both engines filled` +
    (D.hinting === "none" ? " (kept at the largest size, scaled to the others)." : ", hinted at each size.");
  detail.dataset.ready = "1";
}
function closeDetail() {
  stopFlicker();
  detail.hidden = true;
  delete detail.dataset.ready;
  current = -1;
  history.replaceState(null, "", location.pathname + location.search);
}
function step(by) {
  const k = order.indexOf(current);
  if (order.length) openDetail(order[(k + by + order.length) % order.length]);
}
// Flicker: the first column alternates between ours and FreeType, so that a difference moves.
function showEngine(freetype) {
  showingFreeType = freetype;
  detail.dataset.showing = freetype ? "freetype" : "ours";
  for (const { record: r, figure } of shown) {
    paint(figure.querySelector("canvas"), r.width, r.height, ink(freetype ? r.freetype : r.ours));
    figure.querySelector("figcaption").textContent = freetype ? "FreeType (flicker)" : "ours (flicker)";
  }
}
function stopFlicker() {
  if (flickerTimer) clearInterval(flickerTimer);
  flickerTimer = null;
  document.getElementById("flicker").setAttribute("aria-pressed", "false");
  if (showingFreeType) showEngine(false);
  for (const { figure } of shown) figure.querySelector("figcaption").textContent = "ours";
  detail.dataset.showing = "ours";
}
function toggleFlicker() {
  if (flickerTimer) return stopFlicker();
  document.getElementById("flicker").setAttribute("aria-pressed", "true");
  showEngine(true);
  flickerTimer = setInterval(() => showEngine(!showingFreeType), 600);
}
document.getElementById("flicker").addEventListener("click", toggleFlicker);
document.getElementById("close").addEventListener("click", closeDetail);
document.getElementById("previous").addEventListener("click", () => step(-1));
document.getElementById("next").addEventListener("click", () => step(1));
document.getElementById("show-outline").addEventListener("change", (e) => document.body.classList.toggle("no-outline", !e.target.checked));
document.getElementById("show-grid").addEventListener("change", (e) => document.body.classList.toggle("no-grid", !e.target.checked));
document.getElementById("show-numbers").addEventListener("change", (e) => document.body.classList.toggle("show-numbers", e.target.checked));
detail.addEventListener("click", (e) => { if (e.target === detail) closeDetail(); });
document.addEventListener("keydown", (e) => {
  if (detail.hidden || e.target.tagName === "INPUT") return;
  if (e.key === "Escape") closeDetail();
  else if (e.key === "ArrowLeft") step(-1);
  else if (e.key === "ArrowRight") step(1);
  else if (e.key === "f") toggleFlicker();
});
parsed.then(() => {
  const wanted = /^#glyph=(\d+)$/.exec(location.hash);
  if (wanted && position.has(Number(wanted[1]))) openDetail(position.get(Number(wanted[1])));
  document.body.dataset.ready = "1";
  document.body.dataset.buildMs = Math.round(performance.now() - started);
});
})();
