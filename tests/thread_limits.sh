#!/usr/bin/env bash
# Threads that cannot be started (#33): under an address-space limit, `--jobs 256` asks for 256 stacks of 8 MiB,
# far more than the limit. Each command must still finish with exit 0 (fewer threads did the work), or exit
# 2 with one line naming the cause, and never abort (std::terminate, exit 134). A plain build only: the
# sanitizers' shadow memory does not fit such a limit.
set -u
exe=$1 font=$2 out=$3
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
echo "3 commands under an address-space limit: $((3 - failed)) passed"
exit $failed
