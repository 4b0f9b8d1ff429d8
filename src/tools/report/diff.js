// The diff --html page's script: builds the page from GS.data (report.js) in page.html's diff.html body.
"use strict";
(() => {
const D = GS.data, R = D.report, el = GS.el;
const run = document.getElementById("run");
for (const [k, v] of [
  ["old", R.old.font + " (" + R.old.glyphs + " glyphs)"], ["new", R.new.font + " (" + R.new.glyphs + " glyphs)"],
  ["paired by", R.matched_by], ["sizes", R.options.sizes.join(", ") + " px; words at " + R.options.word_size + " px"],
  ["thresholds", "max " + R.options.max_diff + (R.options.mean_diff === null ? "" : ", mean " + R.options.mean_diff) + " levels"],
  ["result", R.changed ? "changed past the thresholds" : "no changes past the thresholds"],
  ["command", el("code", {}, D.command)],
]) run.append(el("dt", {}, k), el("dd", {}, v));

// ---- what changed, in figures and lists --------------------------------------------------------------
const S = R.summary, summary = document.getElementById("summary");
for (const [k, v] of [
  ["glyphs compared", S.glyphs_compared], ["glyphs added", S.added_glyphs], ["glyphs removed", S.removed_glyphs],
  ["code points added", S.added_codepoints], ["code points removed", S.removed_codepoints], ["code points re-mapped", S.remapped_codepoints],
  ["outlines changed", S.outline_changed], ["metrics changed", S.metrics_changed], ["renders changed", S.render_changed],
  ["words changed", S.words_changed + " of " + S.words], ["glyphs that failed to load", S.failed_glyphs],
]) summary.append(el("span", { class: v ? "count-item some" : "count-item" }, el("b", {}, String(v)), " " + k));
const lists = document.getElementById("lists");
const glyphName = (g) => g.name + (g.codepoints.length ? " (" + g.codepoints.join(" ") + ")" : "");
for (const [k, items] of [
  ["added glyphs", R.added_glyphs.map(glyphName)], ["removed glyphs", R.removed_glyphs.map(glyphName)],
  ["added code points", R.added_codepoints], ["removed code points", R.removed_codepoints],
  ["re-mapped code points", R.remapped_codepoints.map((m) => m.codepoint + " " + m.old + " \u2192 " + m.new)],
]) if (items.length) lists.append(el("p", { "data-list": k }, el("strong", {}, k + ": "), el("code", {}, items.join(", "))));

// ---- controls --------------------------------------------------------------------------------------------
const kinds = ["outline", "metrics", "render"];
const kindBoxes = Object.fromEntries(kinds.map((k) => {
  const n = R.glyphs.filter((g) => g.changes.includes(k)).length;
  const box = el("input", { type: "checkbox", checked: true, value: k, "data-filter": "kind" });
  document.getElementById("kinds").append(el("label", {}, box, " " + k + " (" + n + ")"));
  box.addEventListener("change", refresh);
  return [k, box];
}));
const search = document.getElementById("search"), sizeSelect = document.getElementById("size");
const zoom = document.getElementById("zoom"), flicker = document.getElementById("flicker");
R.options.sizes.forEach((px, i) => sizeSelect.append(el("option", { value: i }, px + " px")));
sizeSelect.value = R.options.sizes.length - 1;
for (const c of [search, sizeSelect, zoom]) c.addEventListener(c === search ? "input" : "change", refresh);

// ---- cards: old | new | difference --------------------------------------------------------------------------
const picture = (src, caption, scale) => {
  const img = el("img", { src, alt: caption });
  img.addEventListener("load", () => { img.style.width = img.naturalWidth * scale + "px"; }, { once: true });
  return el("figure", {}, img, el("figcaption", {}, caption));
};
const pictures = (triple, scale) => {
  const [before, after, difference] = triple;
  const old = picture(before, "old", scale);
  old.querySelector("img").dataset.flicker = JSON.stringify([before, after]);
  return el("div", { class: "pictures" }, old, picture(after, "new", scale), picture(difference, "difference", scale));
};
const badges = (changes) => changes.map((c) => el("span", { class: "badge " + c }, c));
function glyphCard(g, i) {
  const size = Number(sizeSelect.value), scale = Number(zoom.value);
  const facts = [];
  if (g.changes.includes("outline"))
    facts.push(g.moved_points ? g.moved_points + (g.moved_points === 1 ? " point" : " points") + " moved, up to " + (+g.max_move.toFixed(1)) + " units"
      : g.old.points + " \u2192 " + g.new.points + " points, " + g.old.contours + " \u2192 " + g.new.contours + " contours" +
        (g.old.components.join() !== g.new.components.join() ? ", components " + g.old.components.join("+") + " \u2192 " + g.new.components.join("+") : ""));
  if (g.changes.includes("metrics")) facts.push("advance " + g.old.advance + " \u2192 " + g.new.advance + ", lsb " + g.old.lsb + " \u2192 " + g.new.lsb);
  const r = g.renders[size];
  if (r) facts.push(R.options.sizes[size] + " px: max " + r.max_diff + ", mean " + r.mean_diff + ", " + r.over8 + " pixels over 8");
  const shots = D.glyph_pictures[i] && D.glyph_pictures[i][size];
  return el("div", { class: "card", role: "listitem", "data-glyph": g.name },
    el("h3", {}, g.name + (g.codepoints.length ? " " + g.codepoints.join(" ") : ""), ...badges(g.changes)),
    shots ? pictures(shots, scale) : el("div", { class: "facts" }, "(no pictures: past --pictured, or not loadable)"),
    el("div", { class: "facts" }, facts.join("; ")));
}
const kPage = 120;
let shown = kPage;
const more = document.getElementById("more");
more.addEventListener("click", () => { shown += kPage; refresh(); });
function refresh() {
  const q = search.value.trim().toLowerCase(), code = /^u\+([0-9a-f]{1,6})$/i.exec(q);
  const wanted = R.glyphs.map((g, i) => [g, i]).filter(([g]) =>
    g.changes.some((k) => kindBoxes[k].checked) || (!g.changes.length && kinds.every((k) => kindBoxes[k].checked)))
    .filter(([g]) => !q || g.name.toLowerCase().includes(q) ||
      (code && g.codepoints.includes("U+" + code[1].toUpperCase().padStart(4, "0"))) ||
      ([...q].length === 1 && g.codepoints.includes(GS.hex(q.codePointAt(0)))));
  const cards = document.getElementById("cards");
  cards.replaceChildren(...wanted.slice(0, shown).map(([g, i]) => glyphCard(g, i)));
  document.getElementById("count").textContent = wanted.length + " of " + R.glyphs.length + " changed glyphs shown";
  more.classList.toggle("hidden", wanted.length <= shown);
  more.textContent = "show " + Math.min(kPage, wanted.length - shown) + " more";
  refreshWords();
}
function refreshWords() {
  const onlyChanged = document.getElementById("changed-words").checked, scale = Math.max(1, Number(zoom.value) / 2);
  const words = R.words.map((w, i) => [w, i]).filter(([w]) => !onlyChanged || w.changes.length);
  document.getElementById("words").replaceChildren(...words.map(([w, i]) => el("div", { class: "card", role: "listitem", "data-word": w.text },
    el("h3", {}, "\u201c" + w.text + "\u201d" + (w.script ? " " + w.script : ""), ...badges(w.changes)),
    pictures(D.word_pictures[i], scale),
    el("div", { class: "facts" }, "max " + w.max_diff + ", mean " + w.mean_diff + "; glyphs " + w.old_glyphs + " \u2192 " + w.new_glyphs +
      (w.kerning_changes ? "; kerning at " + w.kerning_changes : "") + (w.mark_changes ? "; marks at " + w.mark_changes : "")))));
  document.getElementById("word-count").textContent = words.length + " of " + R.words.length + " words shown";
}
document.getElementById("changed-words").addEventListener("change", refreshWords);

// Flicker: every "old" picture shows old and new in turn, so that a moved point or edge jumps out.
let phase = 0, timer = null;
flicker.addEventListener("change", () => {
  clearInterval(timer);
  phase = 0;
  const show = () => {
    for (const img of document.querySelectorAll("img[data-flicker]")) {
      img.src = JSON.parse(img.dataset.flicker)[phase];
      img.parentNode.querySelector("figcaption").textContent = !flicker.checked ? "old" : phase ? "new (flicker)" : "old (flicker)";
    }
  };
  if (flicker.checked) timer = setInterval(() => { phase = 1 - phase; show(); }, 500);
  else show();
});
refresh();
document.body.dataset.ready = "1";
})();
