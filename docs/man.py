"""The man pages, made from the manual's own pages: glyphscan(1) from the README's front matter and
glyphscan-COMMAND(1) from docs/COMMAND.md, so that each fact is written once. A small Markdown to man(7)
translation for the Markdown these pages use: headings, paragraphs, lists, code blocks, tables, inline
code, bold and links; pictures are left out (a terminal shows none).

Usage: man.py SOURCE_DIR OUT_DIR VERSION   (CMake's build runs it; cmake --install puts the pages in man1)
"""
import datetime
import os
import re
import sys

PAGES = {  # page name: (source, the one-line description of NAME)
    "glyphscan": ("README.md", "exact-area glyph rendering over FreeType outlines, checked against FreeType"),
    "glyphscan-render": ("docs/render.md", "text to images"),
    "glyphscan-glyph": ("docs/glyph.md", "one glyph to a PNG"),
    "glyphscan-compare": ("docs/compare.md", "our filler against FreeType, font by font"),
    "glyphscan-diff": ("docs/diff.md", "two fonts, or two versions of one, side by side"),
    "glyphscan-info": ("docs/info.md", "what a font holds"),
    "glyphscan-inspect": ("docs/inspect.md", "control points, listed and drawn"),
    "glyphscan-lint": ("docs/lint.md", "outline checks, with their rules and sources"),
    "glyphscan-curve": ("docs/curve.md", "the splines-and-curves lecture, drawn"),
    "glyphscan-bench": ("docs/performance.md", "glyphscan's speed against FreeType's"),
    "glyphscan-atlas": ("docs/atlas.md", "glyph atlases for GPU text"),
}
# The README's sections that belong in glyphscan(1); the rest of it points to the other pages.
README_SECTIONS = ("A tour", "What every command shares", "The manual", "Licence")


def escape(text):
    text = text.replace("\\", "\\e")
    return re.sub(r"^([.'])", r"\\&\1", text)


def inline(text):
    text = escape(text)
    text = re.sub(r"!\[[^\]]*\]\([^)]*\)", "", text)  # pictures
    text = re.sub(r"\[([^\]]+)\]\(([^)]+)\)", lambda m: m.group(1) if not m.group(2).startswith("http") else f"{m.group(1)} ({m.group(2)})", text)
    text = re.sub(r"\*\*([^*]+)\*\*", r"\\fB\1\\fR", text)
    text = re.sub(r"`([^`]+)`", r"\\fB\1\\fR", text)
    return text.replace("\\e|", "|")  # "\|" in a table cell is a plain bar


def cells(row):
    return [c.strip() for c in re.split(r"(?<!\\)\|", row.strip().strip("|"))]


def translate(markdown):
    out, lines, i = [], markdown.split("\n"), 0
    paragraph = []

    def flush():
        if paragraph:
            out.extend([".PP", inline(" ".join(paragraph))])
            paragraph.clear()

    while i < len(lines):
        line = lines[i]
        if line.startswith("```"):
            flush()
            out.extend([".PP", ".nf", ".RS 2"])
            i += 1
            while i < len(lines) and not lines[i].startswith("```"):
                out.append(escape(lines[i]) or "\\&")
                i += 1
            out.extend([".RE", ".fi"])
        elif line.startswith("### "):
            flush()
            out.append(".SS " + inline(line[4:]))
        elif line.startswith("## "):
            flush()
            out.append(".SH " + inline(line[3:]).upper())
        elif line.startswith("|"):
            flush()
            header = cells(line)
            i += 1  # the separator row
            while i + 1 < len(lines) and lines[i + 1].startswith("|"):
                i += 1
                row = cells(lines[i])
                out.extend([".TP", inline(row[0])])
                rest = [f"{inline(h)}: {inline(c)}" if h and len(row) > 2 else inline(c) for h, c in zip(header[1:], row[1:]) if c]
                out.append("; ".join(rest) if rest else "\\&")
        elif re.match(r"^\s*- ", line):
            flush()
            item = [re.sub(r"^\s*- ", "", line)]
            while i + 1 < len(lines) and lines[i + 1].startswith("  ") and not re.match(r"^\s*- ", lines[i + 1]):
                i += 1
                item.append(lines[i].strip())
            out.extend([".IP \\(bu 2", inline(" ".join(item))])
        elif line.startswith("# ") or not line.strip():
            flush()
        else:
            paragraph.append(line.strip())
        i += 1
    flush()
    return "\n".join(out) + "\n"


def readme_part(text):
    """The README's sections that make glyphscan(1), and its first paragraph as the description."""
    sections = re.split(r"^## ", text, flags=re.M)
    intro = sections[0].split("\n\n")[1]
    kept = [s for s in sections[1:] if s.split("\n", 1)[0].strip() in README_SECTIONS]
    return intro + "\n\n" + "".join("## " + s for s in kept)


def main():
    source, out_dir, version = sys.argv[1:4]
    os.makedirs(out_dir, exist_ok=True)
    date = datetime.date.fromtimestamp(os.path.getmtime(os.path.join(source, "README.md"))).isoformat()
    for name, (path, description) in PAGES.items():
        text = open(os.path.join(source, path), encoding="utf-8").read()
        body = readme_part(text) if path == "README.md" else text
        page = [f'.TH {name.upper()} 1 "{date}" "glyphscan {version}" "glyphscan manual"', ".SH NAME",
                f"{name} \\- {description}", ".SH DESCRIPTION"]
        if name != "glyphscan":
            page.append(f"See \\fBglyphscan {name.split('-', 1)[1]} --help\\fR for the options in brief; this page is the manual's.")
        page.append(translate(body))
        page.append(".SH SEE ALSO\n" + ", ".join(f"\\fB{other}\\fR(1)" for other in PAGES if other != name))
        with open(os.path.join(out_dir, name + ".1"), "w", encoding="utf-8") as f:
            f.write("\n".join(page) + "\n")


if __name__ == "__main__":
    main()
