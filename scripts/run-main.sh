#!/usr/bin/env bash
# The project's main job on bundled data (README "Run the main job"): installs the Debian
# packages, builds bbx, and parses the bundled dump into out/parse/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build/release -j "$(nproc)"
dump=testdata/dumps/wrapped-trigger.txt
mkdir -p out
echo "== bbx-parse $dump"
build/release/apps/bbx-parse/bbx-parse "$dump" -o out/parse
ls -l out/parse
