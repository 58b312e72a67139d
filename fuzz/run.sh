#!/usr/bin/env bash
# Build the parser fuzzer with clang (libFuzzer + ASan + UBSan) and run it for N seconds
# (default 60) on a copy of the seed corpus from testdata/. Fails on any crash, leak, timeout or
# sanitizer report (libFuzzer exits non-zero and leaves crash-*/leak-*/timeout-* files).
#   fuzz/run.sh [SECONDS] [BUILD_DIR]
set -euo pipefail
seconds=${1:-60}
root=$(cd "$(dirname "$0")/.." && pwd)
build=${2:-$root/build-fuzz}
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DBBX_BUILD_FUZZ=ON \
  -DBBX_BUILD_TESTS=OFF -DBBX_BUILD_BENCH=OFF -DBBX_BUILD_RIG=OFF >/dev/null
cmake --build "$build" --target bbx_parse_fuzz -j2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/corpus" "$work/artifacts"
find "$root/testdata" -maxdepth 2 -type f -name '*.txt' -exec cp {} "$work/corpus/" \;
cp "$root"/fuzz/corpus/* "$work/corpus/"  # regressions found by earlier runs
cd "$work"
status=0
"$build/fuzz/bbx_parse_fuzz" -max_total_time="$seconds" -max_len=65536 -timeout=10 \
  -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$work/artifacts/" corpus \
  >"$work/fuzz.log" 2>&1 || status=$?
tail -n 25 "$work/fuzz.log"
if [ "$status" -ne 0 ] || [ -n "$(ls -A "$work/artifacts")" ]; then
  mkdir -p "$root/build-fuzz-artifacts"
  cp -r "$work/artifacts/." "$root/build-fuzz-artifacts/" 2>/dev/null || true
  cp "$work/fuzz.log" "$root/build-fuzz-artifacts/"
  echo "fuzz: FAILED (status $status); artifacts in $root/build-fuzz-artifacts" >&2
  exit 1
fi
echo "fuzz: ok, ${seconds}s without crash, leak or sanitizer report"
