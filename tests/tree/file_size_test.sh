#!/usr/bin/env bash
# Issue 10, acceptance 3: no source file in libs/ over 400 lines, except tables of data that say
# so in their first 5 lines ("table of data").
#   file_size_test.sh SOURCE_DIR
set -euo pipefail
cd "$1"
bad=0
while IFS= read -r f; do
  n=$(wc -l < "$f")
  if [ "$n" -gt 400 ] && ! head -n 5 "$f" | grep -qi "table of data"; then
    echo "FAIL $f: $n lines (limit 400; split it by concept)"
    bad=1
  fi
done < <(find libs -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.cpp.in' \) | sort)
[ "$bad" -eq 0 ] && echo "ok: every libs/ source file is at most 400 lines"
exit "$bad"
