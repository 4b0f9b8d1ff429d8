#!/usr/bin/env bash
# Under an address-space limit (#33). A plain build only: the sanitizers' shadow memory does not fit one.
# 1. Threads that cannot be started: `--jobs 256` asks for 256 stacks of 8 MiB, far more than the limit.
#    Each command must still finish with exit 0 (fewer threads did the work), or exit 2 with one line
#    naming the cause, and never abort (std::terminate, exit 134).
# 2. A text's colour glyph images are kept up to kMaxCachedColorBytes: 400 distinct phases of a 900-pixel
#    COLR v0 glyph, clipped to a small canvas, took 963 MB before (and failed under the limit); 277 MB now.
set -u
exe=$1 font=$2 out=$3 colr=$4
failed=0
for args in "compare --sizes 8 --jobs 256 --font $font" "lint --jobs 256 --font $font" "render --jobs 256 --width 300 Hello,_threads -o $out"; do
  # shellcheck disable=SC2086
  (ulimit -v 400000; exec "$exe" $args) > /dev/null 2> err.txt
  status=$?
  if [ $status -ne 0 ] && { [ $status -ne 2 ] || [ "$(wc -l < err.txt)" -ne 1 ]; }; then
    echo "glyphscan $args under ulimit -v 400000: exit $status" >&2
    cat err.txt >&2
    failed=1
  fi
done
text=$(for i in $(seq 20); do printf 'AAAAAAAAAAAAAAAAAAAA\n'; done)
(ulimit -v 1000000; exec "$exe" render --font "$colr" --size 997.1373 --line-height 1.00731 --subpixel 64 --canvas 64x64 "$text" -o "$out") \
  > /dev/null 2> err.txt
status=$?
if [ $status -ne 0 ]; then
  echo "400 distinct colour glyph images under ulimit -v 1000000: exit $status" >&2
  cat err.txt >&2
  failed=1
fi
echo "4 commands under an address-space limit: $((4 - failed)) passed"
exit $failed
