#!/usr/bin/env bash
# Makes every picture of the README into OUT_DIR (default tests/readme-images) with the commands its captions
# name: docs/readme-images.sh GLYPHSCAN [OUT_DIR]. The test readme_images runs it into a scratch folder and
# compares each picture with the committed one byte for byte, so that a picture the program no longer makes
# fails CI. Needs the set-up's fonts (.ci/install-deps) and, for the overlap figures, Debian's python3-pil.
# One picture is not made here: render-emoji-colrv1.png, from Google's COLR v1 Noto Color Emoji (npm's
# @fontsource/noto-color-emoji), which the set-up does not install.
# One picture is not made here: report-grid.png, a screenshot that the browser test takes (tests/browser;
# chromium's text is not the same byte for byte from machine to machine): copy it from
# build/tests/browser-report after ctest -R browser_report.
# One picture is not made here: report-detail.png, from the same test.
# One picture is not made here: report-lint.png, from the same test.
# One picture is not made here: report-diff.png, from the same test (diff of tests/data/diff-old.ttf and diff-new.ttf).
set -euo pipefail
exe=$(realpath "$1")
out=$(realpath -m "${2:-tests/readme-images}")
cd "$(dirname "$0")/.."
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
g() { "$exe" "$@" > /dev/null; }
cantarell=fonts/Cantarell-Regular.otf
inter=/usr/share/fonts/truetype/inter-vf/Inter.var.ttf

# render
g render "Hello, world!" -o "$out/render-hello.png"
g render --font $cantarell --size 48 --fg "#1a1a80" --bg none "Sphinx of black quartz" -o "$out/render-sphinx.png"
printf 'Roses are red, violets are blue,\nשלום לכם, and مرحبا بكم too:\nsome lines are longer than others are.\n' > "$tmp/poem.txt"
g render --text-file "$tmp/poem.txt" --width 420 --align center --line-height 1.3 -o "$out/render-poem.png"
echo "fi ﬁ AV To" | g render --features "-liga,kern" - -o "$out/render-features.png"
g render --font $inter --variations wght=700 --size 48 "Bold" -o "$out/render-variable.png"
printf 'Name\tRole\tCity\nAlice\tEngineer\tOslo\n' | g render --size 20 --tab-width 12 - -o "$out/render-tabs.png"
g render --size 40 "Emoji 😀 👍🏽 🇨🇭 ❤️ 1️⃣ 👨‍👩‍👧" -o "$out/render-emoji.png"
g render --font tests/data/colr-v0.ttf --size 96 "AB" -o "$out/render-colr.png"
g render --font tests/data/colr-v1.ttf --size 48 "abcdefghijklmnop" -o "$out/render-colrv1-kinds.png"
g render --font-family "IPAGothic" --direction ttb --height 300 "「縦書き」の文章、Latin は横に寝かせる。ー〜…" -o "$out/render-vertical.png"
for blend in linear srgb; do
  g render --size 16 --fg "#ffffff" --bg "#333333" --blend $blend "Hamburgefonstiv: white on dark grey" -o "$out/render-blend-$blend.png"
done

# glyph
g glyph g --invert --scale 3 -o "$out/glyph-g.png"
g glyph --index 68 --size 12 --font $cantarell --scale 8 -o "$out/glyph-a-12px.png"
g glyph --index 68 --size 12 --font $cantarell --scale 8 --engine freetype -o "$out/glyph-a-12px-freetype.png"

# LCD sub-pixels, ours and FreeType's; a distance field drawn 10 times larger, ours and FreeType's; an atlas
g glyph a --size 14 --mode lcd --zoom 12 -o "$out/glyph-a-lcd.png"
g glyph a --size 14 --mode lcd --zoom 12 --engine freetype -o "$out/glyph-a-lcd-freetype.png"
/usr/bin/python3 docs/sdf-figure.py "$exe" $inter A wght=900 "$out/sdf-A-black.png"
g atlas --size 20 -o "$out/atlas-ascii.png"

# compare: the worst glyph's picture, and the contact sheet
for flatten in exact freetype; do
  g compare --font $cantarell --glyphs g --sizes 16 --worst 1 --flatten $flatten --diff-dir "$tmp/g-$flatten"
done
cp "$tmp"/g-exact/worst-01-*.png "$out/compare-g-16px.png"
cp "$tmp"/g-freetype/worst-01-*.png "$out/compare-g-16px-flatten-freetype.png"
g compare --sizes 12 --worst 8 --diff-dir "$tmp/sheet"
cp "$tmp/sheet/contact-sheet.png" "$out/compare-contact-sheet.png"

# inspect
g inspect g --size 16 --show all -o "$out/inspect-g.png"
g inspect --font $cantarell a --size 200 --show fill,outline,points,handles,numbers,start,metrics,legend -o "$out/inspect-cantarell-a.png"

# curve
arch="0,0 30,100 70,100 100,0"
g curve --bezier "$arch" --construction 0.5 --canvas 440x330 -o "$out/curve-pyramid.png"
g curve --bezier "$arch" --split 0.3 --hull --canvas 440x330 -o "$out/curve-split.png"
g curve --catmull-rom "0,0 20,60 50,40 80,90 100,0" --show-tangents --canvas 440x330 -o "$out/curve-catmull-rom.png"
g curve --hermite "0,0 100,0 0,150 0,-150" --canvas 440x330 -o "$out/curve-hermite.png"
g curve --bezier "$arch" --extrapolate -0.5,1.5 --bounds --canvas 440x330 -o "$out/curve-extrapolate.png"
g curve --chaikin 4 --polygon "0,0 50,100 100,0 150,100" --canvas 440x330 -o "$out/curve-chaikin.png"
g curve --bezier "$arch" --bezier "0,80 40,-20 60,120 100,20" --bezier "0,40 100,60" --intersect --canvas 440x330 -o "$out/curve-intersect.png"
g curve --basis bernstein:3 --canvas 440x330 -o "$out/curve-bernstein.png"

# overlaps: ours | FreeType | FreeType 4x4 | exact, with error maps
/usr/bin/python3 docs/overlap-figure.py "$exe" $inter ʃ 32 wght=400 "$out/overlap-esh-32px.png"
/usr/bin/python3 docs/overlap-figure.py "$exe" $inter A 16 wght=900 "$out/overlap-A-black-16px.png"
