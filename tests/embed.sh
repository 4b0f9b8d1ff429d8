#!/usr/bin/env bash
# Builds tests/embed (a C++17 host with no build type) against this source tree, by add_subdirectory or by
# FetchContent, with the rasterizer alone (-DGLYPHSCAN_TEXT=OFF: what a host that only draws glyphs
# needs), and runs its program. Usage: embed.sh SOURCE WORK subdirectory|fetch
set -euo pipefail
source=$(realpath "$1") work=$2 mode=$3
rm -rf "$work"
fetch=OFF
[ "$mode" = fetch ] && fetch=ON
cmake -S "$source/tests/embed" -B "$work" -DGLYPHSCAN_SOURCE="$source" -DGLYPHSCAN_HOST_FETCH=$fetch -DGLYPHSCAN_TEXT=OFF > "$work.log" 2>&1 ||
  { cat "$work.log"; exit 1; }
cmake --build "$work" -j2 >> "$work.log" 2>&1 || { tail -40 "$work.log"; exit 1; }
"$work/host"
