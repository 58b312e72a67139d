#!/usr/bin/env bash
# Same inputs + --date give the same bytes (ctest report.deterministic; docs/bbx-report.md): two
# runs from two working directories with the same command line, every output compared.
#   deterministic_test.sh BBX_REPORT DUMP FACTORY_DUMP WORKDIR
set -euo pipefail
tool=$1 dump=$(realpath "$2") factory=$(realpath "$3") work=$4
rm -rf "$work" && mkdir -p "$work/a" "$work/b"
for d in a b; do
  (cd "$work/$d" && "$tool" "$dump" --factory "$factory" --case case=T-1 --date 2026-12-16T12:00:00Z -o out --no-pdf -q)
done
n=0
for f in "$work"/a/out/*; do
  cmp "$f" "$work/b/out/$(basename "$f")"
  n=$((n + 1))
done
[ "$n" -ge 10 ] || { echo "FAIL only $n outputs"; exit 1; }
grep -q 'data-k="dv_long_bounds_kmh"' "$work/a/out/report.html" || { echo "FAIL report.html has no event"; exit 1; }
echo "$n outputs identical"
