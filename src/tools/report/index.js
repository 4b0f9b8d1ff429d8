// The index page's script: the records of a run over many fonts (GS.data.records, each what --jsonl
// holds without its report), worst first: fonts that could not be read, then failed ones, then by score.
"use strict";
(() => {
const D = GS.data, el = GS.el;
const records = D.records.slice();
const rank = (r) => [r.status === "error" ? 0 : 1, r.failed ? 0 : 1, -r.score];
records.sort((a, b) => {
  const x = rank(a), y = rank(b);
  for (let i = 0; i < x.length; i++) if (x[i] !== y[i]) return x[i] - y[i];
  return a.font < b.font ? -1 : a.font > b.font ? 1 : 0;
});
const failed = records.filter((r) => r.failed).length, errors = records.filter((r) => r.status === "error").length;
const run = document.getElementById("run");
for (const [k, v] of [["command", D.command], ["fonts", records.length + ": " + failed + " failed, " + errors + " could not be read or checked"],
  ["command line", el("code", {}, D.command_line)]]) run.append(el("dt", {}, k), el("dd", {}, v));
// The summary's fields, as columns, in the order the records give them.
const columns = [];
for (const r of records) for (const k of Object.keys(r.summary || {})) if (!columns.includes(k)) columns.push(k);
const diff = D.command === "diff";
const head = ["", "font", ...(diff ? ["new font"] : []), "status", "score", ...columns.map((c) => c.replace(/_/g, " "))];
document.querySelector("#fonts thead").append(el("tr", {}, ...head.map((h, i) => el("th", { class: i < 2 ? "left" : "" }, h))));
const body = document.querySelector("#fonts tbody");
const rows = records.map((r, i) => {
  const name = r.page ? el("a", { href: r.page }, r.font) : r.font;
  const status = r.status === "error" ? "error" : r.failed ? "FAILED" : "ok";
  const tr = el("tr", { class: r.failed ? "failed" : "", "data-font": r.font },
    el("td", {}, String(i + 1)), el("td", { class: "path" }, name), ...(diff ? [el("td", { class: "path" }, r.new_font)] : []),
    el("td", { class: "status" }, status), el("td", {}, String(r.score)),
    ...(r.status === "error" ? [el("td", { class: "error", colspan: columns.length }, r.error)]
      : columns.map((c) => el("td", {}, r.summary[c] === undefined ? "" : String(r.summary[c])))));
  return [r, tr];
});
body.append(...rows.map(([, tr]) => tr));
const search = document.getElementById("search"), problems = document.getElementById("problems");
function refresh() {
  const q = search.value.trim().toLowerCase();
  let n = 0;
  for (const [r, tr] of rows) {
    const show = (!q || (r.font + " " + (r.new_font || "")).toLowerCase().includes(q)) && (!problems.checked || r.failed || r.status === "error");
    tr.classList.toggle("hidden", !show);
    n += show;
  }
  document.getElementById("count").textContent = n + " of " + rows.length + " fonts shown";
}
search.addEventListener("input", refresh);
problems.addEventListener("change", refresh);
refresh();
document.body.dataset.ready = "1";
})();
