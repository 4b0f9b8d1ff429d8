#!/usr/bin/env bash
# Every command the binary lists has its man page, glyphscan(1) names them all, and man(1) reads each one
# without a warning (groff's, from man --warnings). Usage: man_pages.sh GLYPHSCAN MAN_DIR
set -euo pipefail
exe=$1 dir=$2
failed=0
commands=$("$exe" --help | awk '/^commands:/ {on = 1; next} on && /^  [a-z]/ {print $1} on && /^$/ {on = 0}')
[ -n "$commands" ] || { echo "glyphscan --help lists no commands" >&2; exit 1; }
for page in glyphscan $(printf 'glyphscan-%s\n' $commands); do
  file="$dir/$page.1"
  if [ ! -s "$file" ]; then
    echo "no man page $page(1)" >&2
    failed=1
    continue
  fi
  warnings=$(LC_ALL=C.UTF-8 MANWIDTH=100 man --warnings -E UTF-8 -l "$file" 2>&1 >/dev/null || true)
  if [ -n "$warnings" ]; then
    echo "$page(1): $warnings" >&2
    failed=1
  fi
  [ "$page" = glyphscan ] || grep -q "fB$page\\\\fR(1)" "$dir/glyphscan.1" || { echo "glyphscan(1) does not name $page(1)" >&2; failed=1; }
done
echo "$(echo $commands | wc -w) commands, each with its man page"
exit $failed
