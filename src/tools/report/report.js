"use strict";
// Shared by glyphscan's report pages (compare.html, lint.html): the embedded data, elements, glyph labels,
// outlines as SVG paths (FreeType's contour rules), and the pictures' compressed records.
const GS = {};

GS.data = JSON.parse(document.getElementById("report-data").textContent);

// el("div", {class: "x", onclick: f}, child, "text", ...): an element with attributes and children.
GS.el = (tag, attrs = {}, ...children) => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k.startsWith("on")) e.addEventListener(k.slice(2), v);
    else if (v !== undefined && v !== null && v !== false) e.setAttribute(k, v === true ? "" : v);
  }
  for (const c of children) if (c !== null && c !== undefined) e.append(c);
  return e;
};
GS.svg = (tag, attrs = {}) => {
  const e = document.createElementNS("http://www.w3.org/2000/svg", tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  return e;
};

// A character a reader can see: control and separator code points are shown by number only.
GS.visible = (u) => u >= 0x20 && !(u >= 0x7f && u < 0xa0) && !(u >= 0xd800 && u < 0xe000) && u !== 0xad;
GS.hex = (u) => "U+" + u.toString(16).toUpperCase().padStart(4, "0");
// [index, name, code point] -> "36 A U+0041 A"
GS.label = (g) => {
  const [index, name, u] = g;
  let s = String(index);
  if (u >= 0 && GS.visible(u)) s += " " + String.fromCodePoint(u);
  if (u >= 0) s += " " + GS.hex(u);
  if (name) s += " " + name;
  return s;
};
// Does a glyph match a search? One character: that character (or, a digit, that index too); otherwise
// U+XXXX, an index, or part of a name (any case).
GS.matcher = (query) => {
  const q = query.trim();
  if (!q) return () => true;
  const chars = [...q];
  if (chars.length === 1) {
    const u = chars[0].codePointAt(0);
    return ([index, , cp]) => cp === u || (/\d/.test(q) && index === Number(q));
  }
  const code = /^u\+([0-9a-f]{1,6})$/i.exec(q);
  const lower = q.toLowerCase();
  return ([index, name, u]) =>
    (code && u === parseInt(code[1], 16)) || (/^\d+$/.test(q) && index === Number(q)) || (!!name && name.toLowerCase().includes(lower));
};

// One contour as an SVG path, by FreeType's rules (FT_Outline_Decompose): points are [x, y, tag] with tag 0
// on the curve, 1 a conic control, 2 a cubic control; two conics in a row imply an on-curve point midway; a
// contour that starts off the curve starts at its last point if that is on it, else midway between its
// first and last. `at(p)` maps a point to the drawing's frame.
GS.contourPath = (points, at) => {
  const n = points.length;
  if (!n) return "";
  const xy = (p) => at(p).map((v) => +v.toFixed(3)).join(" ");
  const mid = (a, b) => [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, 0];
  let start, from = 0, to = n;
  if (points[0][2] === 0) { start = points[0]; from = 1; }
  else if (points[n - 1][2] === 0) { start = points[n - 1]; to = n - 1; }
  else start = mid(points[0], points[n - 1]);
  let d = "M" + xy(start), conic = null;
  const cubic = [];
  const onTo = (p) => {
    if (conic) d += "Q" + xy(conic) + " " + xy(p);
    else if (cubic.length === 2) d += "C" + xy(cubic[0]) + " " + xy(cubic[1]) + " " + xy(p);
    else d += "L" + xy(p);
    conic = null;
    cubic.length = 0;
  };
  for (let i = from; i < to; i++) {
    const p = points[i];
    if (p[2] === 0) onTo(p);
    else if (p[2] === 1) {
      if (conic) onTo(mid(conic, p));
      conic = p;
    } else cubic.push(p);
  }
  onTo(start);
  return d + "Z";
};
// The implied on-curve points of a contour: midway between two conic controls in a row.
GS.impliedPoints = (points) => {
  const out = [];
  for (let i = 0; i < points.length; i++) {
    const a = points[i], b = points[(i + 1) % points.length];
    if (points.length > 1 && a[2] === 1 && b[2] === 1) out.push([(a[0] + b[0]) / 2, (a[1] + b[1]) / 2]);
  }
  return out;
};
// The outline's drawing: filled path (optional), stroke, handles, points (on: filled, control: hollow,
// implied: small), in a <g>. `radius` is the point size in the frame's units.
GS.drawOutline = (contours, at, radius, fill) => {
  const g = GS.svg("g", { class: "outline" });
  const d = contours.map((c) => GS.contourPath(c, at)).join("");
  g.append(GS.svg("path", { d, class: fill ? "glyph filled" : "glyph", "fill-rule": "nonzero" }));
  for (const c of contours) {
    for (let i = 0; i < c.length; i++) {  // handles: each control point to its on-curve neighbours
      if (c[i][2] === 0) continue;
      for (const j of [i - 1, i + 1]) {
        const q = c[(j + c.length) % c.length];
        if (q[2] !== 0) continue;
        const [x1, y1] = at(c[i]), [x2, y2] = at(q);
        g.append(GS.svg("line", { x1, y1, x2, y2, class: "handle" }));
      }
    }
    for (const p of c) {
      const [cx, cy] = at(p);
      g.append(GS.svg("circle", { cx, cy, r: radius, class: p[2] === 0 ? "on" : "off" }));
    }
    for (const p of GS.impliedPoints(c)) {
      const [cx, cy] = at(p);
      g.append(GS.svg("circle", { cx, cy, r: radius * 0.6, class: "implied" }));
    }
  }
  return g;
};

// The compare page's pictures: chunk k of deflated, base64 items (CompareHtmlData::chunk writes them),
// decoded on demand into one list per glyph of one item per size (null where none was kept):
// {width, height, x64, y64 (the pen on the canvas, 26.6, y down), ours, freetype, truth, contours}, where
// contours are in 26.6 relative to the pen, y down, or null when another size's outline stands for them.
GS.varints = (bytes) => {
  let at = 0;
  const next = () => {
    let v = 0, shift = 1;
    for (;;) {
      const b = bytes[at++];
      v += (b & 127) * shift;
      if (b < 128) return v;
      shift *= 128;
    }
  };
  const signed = () => {
    const z = next();
    return z % 2 ? -(z + 1) / 2 : z / 2;
  };
  const take = (n) => bytes.subarray(at, (at += n));
  return { next, signed, take, byte: () => bytes[at++] };
};
GS.undelta = (base, delta) => {
  const out = new Uint8Array(base.length);
  for (let i = 0; i < base.length; i++) out[i] = (base[i] + delta[i]) & 255;
  return out;
};
GS.parseChunk = (bytes, glyphs, sizes, truth) => {
  const r = GS.varints(bytes), items = [];
  for (let k = 0; k < glyphs * sizes; k++) {
    if (!r.next()) { items.push(null); continue; }
    items.push({ width: r.next(), height: r.next(), x64: r.signed(), y64: r.signed(), hasOutline: r.next() === 1, contours: null });
  }
  const kept = items.filter(Boolean);
  for (const i of kept) i.ours = r.take(i.width * i.height);
  for (const i of kept) i.freetype = GS.undelta(i.ours, r.take(i.width * i.height));
  for (const i of kept) i.truth = truth ? GS.undelta(i.ours, r.take(i.width * i.height)) : null;
  for (const i of kept) {
    if (!i.hasOutline) continue;
    i.contours = [];
    let x = 0, y = 0;
    for (let c = r.next(); c > 0; c--) {
      const points = [];
      for (let n = r.next(); n > 0; n--) {
        const tag = r.byte();
        x += r.signed();
        y += r.signed();
        points.push([x, y, tag]);
      }
      i.contours.push(points);
    }
  }
  const out = [];
  for (let g = 0; g * sizes < items.length; g++) out.push(items.slice(g * sizes, (g + 1) * sizes));
  return out;
};
// A chunk's characters back to its bytes (CompareHtmlData's script_bytes): the page is windows-1252,
// whose bytes 0x80-0x9f are these characters; '=' escapes the next byte, moved up by 64.
GS.cp1252 = new Map([0x20ac, 0x81, 0x201a, 0x192, 0x201e, 0x2026, 0x2020, 0x2021, 0x2c6, 0x2030, 0x160, 0x2039, 0x152, 0x8d,
  0x17d, 0x8f, 0x90, 0x2018, 0x2019, 0x201c, 0x201d, 0x2022, 0x2013, 0x2014, 0x2dc, 0x2122, 0x161, 0x203a, 0x153, 0x9d,
  0x17e, 0x178].map((u, k) => [u, 0x80 + k]));
GS.scriptBytes = (text) => {
  const out = new Uint8Array(text.length);
  let n = 0;
  for (let i = 0; i < text.length; i++) {
    let c = text.charCodeAt(i);
    if (c === 0x3d) c = text.charCodeAt(++i) - 64;
    else if (c > 0xff) c = GS.cp1252.get(c);
    out[n++] = c;
  }
  return out.subarray(0, n);
};
GS.chunks = new Map();
GS.chunk = (k, glyphs, sizes, truth) => {
  if (!GS.chunks.has(k)) {
    const text = document.getElementById("chunk-" + k).textContent;
    const binary = GS.scriptBytes(text);
    const stream = new Blob([binary]).stream().pipeThrough(new DecompressionStream("deflate"));
    GS.chunks.set(k, new Response(stream).arrayBuffer().then((buffer) => GS.parseChunk(new Uint8Array(buffer), glyphs, sizes, truth)));
  }
  return GS.chunks.get(k);
};
