#!/usr/bin/env bash
# The project's main job on bundled data (README "Run the main job"): installs the Debian
# packages, builds bbx, then runs the whole pipeline on dumps the real firmware printed on the
# simulated board (testdata/rig/):
#   1. bbx-parse  the city-drive frontal-crash dump        -> out/parse/
#   2. bbx-calib  factory calibration from the factory dump -> out/calib.json
#   3. bbx-fuse   MARG orientation of the crash dump        -> out/orientation.csv (+ .json)
#   4. bbx-report the forensic report of the crash dump       -> out/report/report.html (+ .pdf)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build/release -j "$(nproc)" --target bbx-parse bbx-calib bbx-fuse bbx-report
bin=build/release/apps
crash=testdata/rig/city_drive_frontal_crash/dump.txt
factory=testdata/rig/factory_calibration/dump.txt
mkdir -p out
echo "== 1. bbx-parse $crash"
"$bin/bbx-parse/bbx-parse" "$crash" -o out/parse
echo "== 2. bbx-calib factory $factory"
"$bin/bbx-calib/bbx-calib" factory "$factory" -o out/calib.json
echo "== 3. bbx-fuse --marg $crash"
"$bin/bbx-fuse/bbx-fuse" "$crash" --marg --init identity --calib out/calib.json -o out/orientation.csv
echo "== 4. bbx-report $crash"
"$bin/bbx-report/bbx-report" "$crash" --calib out/calib.json --factory "$factory" --case "case=bundled frontal crash" \
  -o out/report -q
echo "== done: out/parse/ (imu.csv gps.csv poweron.json factory.json health.json events.json parse-report.json)," \
     "out/calib.json, out/orientation.csv, out/orientation.json, out/report/"
echo "== report: $(pwd)/out/report/report.html"
if [ -f out/report/report.pdf ]; then echo "== report (PDF): $(pwd)/out/report/report.pdf"; fi
