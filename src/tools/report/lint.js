// The lint --html page's script: builds the page from GS.data (report.js) in page.html's lint.html body.
"use strict";
(() => {
const D = GS.data, el = GS.el;
const started = performance.now();
const run = document.getElementById("run");
const issueCount = D.issues.reduce((n, list) => n + list.length, 0);
for (const [k, v] of [
  ["font", D.font], ["instance", D.instance], ["format", `${D.format}, ${D.units_per_em} units per em`],
  ["glyphs", `${D.glyphs_checked} checked, ${D.glyphs.length} with issues`],
  ["issues", `${D.errors} errors, ${D.warnings} warnings, ${D.info} info (${issueCount} in all)`],
  ["joins", `${D.joins[0]} C0 (corners), ${D.joins[1]} G1, ${D.joins[2]} C1`],
  ["checks", D.checks.join(", ")], ["command", el("code", {}, D.command)],
]) run.append(el("dt", {}, k), el("dd", {}, v));

// ---- filters: severity, check, search ---------------------------------------------------------------------
const count = (pred) => D.issues.reduce((n, list) => n + list.filter(pred).length, 0);
const boxes = (where, names, counter, label) => Object.fromEntries(names.map((name) => {
  const box = el("input", { type: "checkbox", checked: true, value: name, "data-filter": label });
  where.append(el("label", {}, box, ` ${name} (${counter(name)})`));
  box.addEventListener("change", refresh);
  return [name, box];
}));
const severityBoxes = boxes(document.getElementById("severities"), ["error", "warning", "info"], (s) => count((i) => i[1] === s), "severity");
const checkBoxes = boxes(document.getElementById("checks"), D.checks, (c) => count((i) => i[0] === c), "check");
const search = document.getElementById("search"), order = document.getElementById("order");
search.addEventListener("input", refresh);
order.addEventListener("change", refresh);
document.getElementById("all-checks").addEventListener("click", () => { for (const b of Object.values(checkBoxes)) b.checked = true; refresh(); });
document.getElementById("no-checks").addEventListener("click", () => { for (const b of Object.values(checkBoxes)) b.checked = false; refresh(); });

// ---- a glyph's card: its outline in font units with each issue's spot numbered --------------------------
function card(i, issues) {
  const g = D.glyphs[i], outline = D.outlines[i];
  const contours = outline.contours.map((c) => {
    const points = [];
    for (let k = 0; k < c.length; k += 3) points.push([c[k], c[k + 1], c[k + 2]]);
    return points;
  });
  const xs = [0, outline.advance, ...contours.flat().map((p) => p[0]), ...issues.map((s) => s[4])];
  const ys = [0, ...contours.flat().map((p) => p[1]), ...issues.map((s) => s[5])];
  const x0 = Math.min(...xs), x1 = Math.max(...xs), y0 = Math.min(...ys), y1 = Math.max(...ys);
  const side = Math.max(x1 - x0, y1 - y0, D.units_per_em / 4) * 1.12;
  const cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
  const svg = GS.svg("svg", { viewBox: `${cx - side / 2} ${-cy - side / 2} ${side} ${side}`, role: "img", "aria-label": "glyph " + GS.label(g) });
  for (const y of [0, D.metrics.ascender, D.metrics.descender])
    svg.append(GS.svg("line", { x1: cx - side, x2: cx + side, y1: -y, y2: -y, class: "metric" }));
  svg.append(GS.drawOutline(contours, (p) => [p[0], -p[1]], side / 160, true));
  const list = el("ol");
  // Numbers on the drawing only while they can be read; the list shows its first kListed, the rest on demand.
  const kNumbered = 30, kListed = 25;
  const spots = issues.map((s, k) => {
    const [check, severity, contour, point, x, y, message] = s;
    const spot = GS.svg("circle", { cx: x, cy: -y, r: side / 36, class: "spot " + severity, "data-check": check });
    svg.append(spot);
    if (issues.length <= kNumbered) {
      const number = GS.svg("text", { x: x + side / 30, y: -y - side / 30, "font-size": side / 18, class: "number", fill: `var(--${severity})` });
      number.textContent = k + 1;
      svg.append(number);
    }
    const where = `contour ${contour}` + (point >= 0 ? ` point ${point}` : "") + ` at (${x}, ${y})`;
    const item = el("li", { "data-check": check, "data-severity": severity },
      el("span", { class: "badge " + severity }, severity), " ", el("strong", {}, check), " ", el("span", { class: "where" }, where), ": ", message);
    item.addEventListener("mouseenter", () => spot.classList.add("hot"));
    item.addEventListener("mouseleave", () => spot.classList.remove("hot"));
    if (k >= kListed) item.classList.add("hidden");
    list.append(item);
    return spot;
  });
  const rest = issues.length > kListed ? el("button", { class: "link" }, `show all ${issues.length}`) : null;
  if (rest)
    rest.addEventListener("click", () => {
      for (const item of list.querySelectorAll("li.hidden")) item.classList.remove("hidden");
      rest.remove();
    });
  const badges = ["error", "warning", "info"].map((s) => {
    const n = issues.filter((i) => i[1] === s).length;
    return n ? el("span", { class: "badge " + s }, `${n} ${s}`) : null;
  });
  return el("div", { class: "card", role: "listitem", "data-index": g[0], "data-spots": spots.length }, el("h3", {}, GS.label(g), ...badges), svg, list, rest);
}

const cards = document.getElementById("cards"), more = document.getElementById("more");
const kPage = 120;  // cards drawn at a time: a font can have thousands of glyphs with issues
let matching = [], drawn = 0;
function drawMore() {
  const next = matching.slice(drawn, drawn + kPage);
  cards.append(...next.map(({ i, issues }) => card(i, issues)));
  drawn += next.length;
  more.classList.toggle("hidden", drawn >= matching.length);
  more.textContent = `show ${Math.min(kPage, matching.length - drawn)} more (${matching.length - drawn} left)`;
  document.getElementById("count").textContent =
    `${matching.length} glyphs with ${matching.reduce((n, m) => n + m.issues.length, 0)} issues match; ${drawn} drawn`;
}
more.addEventListener("click", drawMore);
function refresh() {
  const match = GS.matcher(search.value);
  matching = [];
  D.glyphs.forEach((g, i) => {
    if (!match(g)) return;
    const rank = { error: 0, warning: 1, info: 2 };
    const issues = D.issues[i].filter((s) => severityBoxes[s[1]].checked && checkBoxes[s[0]] && checkBoxes[s[0]].checked)
      .sort((a, b) => rank[a[1]] - rank[b[1]]);  // stable: each severity in lint's order
    if (issues.length) matching.push({ i, issues });
  });
  // Most severe first: errors, then warnings, then information, and more of them before fewer.
  const weight = ({ issues }) => issues.reduce((w, s) => w + (s[1] === "error" ? 1e6 : s[1] === "warning" ? 1e3 : 1), 0);
  if (order.value === "severity") matching.sort((a, b) => weight(b) - weight(a) || a.i - b.i);
  else if (order.value === "count") matching.sort((a, b) => b.issues.length - a.issues.length || a.i - b.i);
  cards.replaceChildren();
  drawn = 0;
  drawMore();
}
refresh();
document.body.dataset.ready = "1";
document.body.dataset.buildMs = Math.round(performance.now() - started);
})();
