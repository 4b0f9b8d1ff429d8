#!/bin/bash
# The house's rules, checked on the tree (docs/design.md, "The house"):
#  1. every installed header but the FreeType bridge compiles on its own with nothing but include/ on the
#     include path: no FreeType, libpng, HarfBuzz or any other project's headers;
#  2. each library's headers and sources include only their own library's and those below it
#     (raster < font < tools < text): dependencies run one way.
# usage: header_layers.sh SOURCE_DIR CXX
set -euo pipefail
src=$1 cxx=$2
cd "$src"
fail=0
for h in $(cd include && find glyphscan -name '*.hpp' | sort); do
  [ "$h" = glyphscan/font/freetype.hpp ] && continue
  if ! out=$(echo "#include \"$h\"" | "$cxx" -std=c++20 -fsyntax-only -Iinclude -x c++ - 2>&1); then
    echo "$h does not compile on its own with only include/: ${out%%$'\n'*}"; fail=1
  fi
  # Some projects' headers sit where the compiler looks anyway (png.h, zlib.h): named, they are refused too.
  if other=$(grep -oE '#include <(ft2build|png|zlib|hb[a-z-]*|fribidi[a-z-]*|fontconfig/[a-z]*|unicode/[a-z]*)\.h>' "include/$h"); then
    echo "$h includes another project's header: $other"; fail=1
  fi
done
# What each library may include, by folder.
declare -A allowed=([raster]="raster" [font]="raster font" [tools]="raster font tools" [text]="raster font tools text")
for layer in raster font tools text; do
  for f in $(find include/glyphscan/$layer src/$layer -name '*.hpp' -o -name '*.cpp' 2>/dev/null | sort); do
    [ -f "$f" ] || continue
    while read -r used; do
      ok=0
      for a in ${allowed[$layer]}; do [ "$used" = "$a" ] && ok=1; done
      [ $ok = 1 ] || { echo "$f ($layer) includes a $used header: $layer may include only ${allowed[$layer]}"; fail=1; }
    done < <(grep -oE '#include "(glyphscan/)?(raster|font|tools|text)/' "$f" | sed -E 's#.*"(glyphscan/)?##; s#/$##' | sort -u)
  done
done
[ $fail = 0 ] && echo "header_layers: every header stands alone and every include runs down the layers"
exit $fail
