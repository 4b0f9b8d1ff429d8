#!/usr/bin/env bash
# Every shell example of the README and of the manual (docs/*.md) runs: each line of a ``` block (not cpp, cmake or text) that calls glyphscan
# (as `glyphscan`, `./build/glyphscan`, `./build/glyphscan-bench`, or after a pipe), with a trailing `\` joining the next line, and the
# lines that make its input files (`printf ... >`), run in one scratch folder with the repository's fonts/
# and tests/ beside it, glyphscan being the build's. A command passes when it exits 0, or 1 for a check
# that found failures (the thresholds of compare, the errors of lint); 2 (bad usage), a crash or a
# timeout fails. The two set-up commands are left out: CI runs them itself.
set -uo pipefail
exe=$(realpath "$1") source=$(realpath "$2") work=$3
rm -rf "$work" && mkdir -p "$work/bin" && cd "$work" || exit 2
ln -s "$source/fonts" fonts && ln -s "$source/tests" tests && mkdir build
ln -s "$exe" bin/glyphscan && ln -s "$exe" build/glyphscan
ln -s "$(dirname "$exe")/glyphscan-bench" build/glyphscan-bench  # the benchmark executable, built beside it
export PATH="$work/bin:$PATH"
failed=0 ran=0
while IFS= read -r command; do
  ran=$((ran + 1))
  timeout 120 bash -c "$command" > out.txt 2>&1 < /dev/null
  status=$?
  if [ $status -ne 0 ] && [ $status -ne 1 ]; then
    echo "README example failed (exit $status): $command" >&2
    sed 's/^/    /' out.txt | head -5 >&2
    failed=1
  fi
done < <(/usr/bin/env python3 - "$source/README.md" "$source"/docs/*.md <<'PY'
import re, sys
text = "".join(open(path, encoding="utf-8").read() for path in sys.argv[1:])
for lang, block in re.findall(r"```(\w*)\n(.*?)```", text, re.S):
    if lang in ("cpp", "cmake", "text"):  # code, and pictures or listings in text
        continue
    lines, joined = [], ""
    for line in block.splitlines():
        if line.endswith("\\"):
            joined += line[:-1] + " "
            continue
        lines.append(joined + line)
        joined = ""
    for line in lines:
        words = line.strip()
        if words.startswith("bash .ci/install-deps"):
            continue  # the set-up commands
        if re.match(r"(\./build/)?glyphscan\b", words) or re.search(r"\|\s*glyphscan\b", words) or re.match(r"printf .*>", words):
            print(words)
PY
)
echo "$ran README examples run"
exit $failed
