#!/usr/bin/env bash
# The project's test command (README "Run the tests"; .ci/run calls exactly this).
#  1. installs the Debian packages (scripts/install-deps.sh),
#  2. builds Release (without bench/) and runs the whole ctest suite (unit + e2e),
#  3. builds the unit tests with AddressSanitizer + UndefinedBehaviorSanitizer and runs them,
#  4. runs the reader fuzzers (libFuzzer, clang; five readers + the dump writers) for BBX_FUZZ_SECONDS (default 90) in total (split in fuzz/run.sh).
# Build trees: build/release, build/asan, build/fuzz. Exit status non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${BBX_JOBS:-$(nproc)}

bash scripts/install-deps.sh

echo "== release build + all tests"
# Benchmarks are measured by hand (bench/README.md), not run here: not built, to keep CI short.
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release -DBBX_BUILD_BENCH=OFF
cmake --build build/release -j "$jobs"
ctest --test-dir build/release --output-on-failure -j "$jobs"

echo "== ASan + UBSan build + unit tests"
# -O1 -g1: what the sanitizer documentation recommends (usable stacks, line tables) at about half
# the compile time of -O2 -g with Eigen and Ceres.
cmake -S . -B build/asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBBX_SANITIZE=ON \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
      -DBBX_BUILD_BENCH=OFF -DBBX_BUILD_RIG=OFF
cmake --build build/asan -j "$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build/asan --output-on-failure -j "$jobs" -LE "e2e|browser|montecarlo"
# Left out sanitized: browser (Chromium time; bbx-report runs sanitized in report.setup and
# .deterministic) and montecarlo (16 drives x 5 scenarios through the navigator the sanitized nav
# tests run: minutes under ASan against 12 s in the release run above, which checks it).

echo "== fuzz every reader for ${BBX_FUZZ_SECONDS:-90} s"
bash fuzz/run.sh "${BBX_FUZZ_SECONDS:-90}" "$PWD/build/fuzz"
