#!/usr/bin/env bash
# The README's pictures are what the program makes now: docs/readme-images.sh into a scratch folder, each
# picture compared byte for byte with the committed one (tests/readme-images). To update them after a
# change that alters them: docs/readme-images.sh build/glyphscan, and commit the pictures.
set -euo pipefail
exe=$1 source=$2 work=$3
rm -rf "$work"
bash "$source/docs/readme-images.sh" "$exe" "$work"
stale=0
for made in "$work"/*.png; do
  name=$(basename "$made")
  if ! cmp -s "$made" "$source/tests/readme-images/$name"; then
    echo "tests/readme-images/$name differs from what docs/readme-images.sh makes now" >&2
    stale=1
  fi
done
# Every committed picture is made by the script, but the one it names as made by hand.
for committed in "$source"/tests/readme-images/*.png; do
  name=$(basename "$committed")
  if [ ! -e "$work/$name" ] && ! grep -q "^# One picture is not made here: $name" "$source/docs/readme-images.sh"; then
    echo "tests/readme-images/$name is made by nothing in docs/readme-images.sh" >&2
    stale=1
  fi
done
exit $stale
