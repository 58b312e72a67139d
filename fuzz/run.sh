#!/usr/bin/env bash
# Build every libFuzzer target with clang (libFuzzer + ASan + UBSan) and run each for its share of
# SECONDS (default 90) on a copy of its seed corpus. Fails on any crash, leak, timeout or sanitizer
# report (libFuzzer exits non-zero and leaves crash-*/leak-*/timeout-* files).
#   fuzz/run.sh [SECONDS] [BUILD_DIR]
# Time split (percent of SECONDS), where the inputs are richest and the code deepest:
#   dump 45 (the dump grammar: sections, records, ring unrolling, cross-checks), dump outputs 10
#   (bbx-parse's writers on the parse result), imu.csv 15 (two readers and the whole fuse driver),
#   calibration JSON 10, scenario JSON 10, MATLAB txt 10.
# Seeds are small (every one under its -max_len, so none is cut): the dump seeds are
# fuzz/corpus/dump/ (made by fuzz/make_seeds.py: every section kind of formats 1 and 2 and corrupt
# variants of every structural line kind) plus testdata/corrupt/; whole rig dumps are not seeds
# (40-600 KB each). imu.csv and calibration JSON seeds: fuzz/corpus/imu_csv/, calib_json/.
# Rates measured per target: fuzz/README.md.
set -euo pipefail
seconds=${1:-90}
# A fixed mutation seed (default 1) makes a CI finding reproducible: rerun with the same seed and
# time. BBX_FUZZ_SEED=0 lets libFuzzer pick one (for long runs by hand).
fuzz_seed=${BBX_FUZZ_SEED:-1}
root=$(cd "$(dirname "$0")/.." && pwd)
build=${2:-$root/build-fuzz}
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DBBX_BUILD_FUZZ=ON \
  -DBBX_BUILD_TESTS=OFF -DBBX_BUILD_BENCH=OFF -DBBX_BUILD_RIG=OFF >/dev/null
targets="bbx_parse_fuzz bbx_parse_outputs_fuzz bbx_imu_csv_fuzz bbx_calib_json_fuzz bbx_scenario_json_fuzz bbx_matlab_txt_fuzz"
# shellcheck disable=SC2086
cmake --build "$build" --target $targets -j2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
seed() {  # seed DIR FILE...: copy existing seed files into a corpus directory
  local dir=$1
  shift
  mkdir -p "$dir"
  for f in "$@"; do [ -f "$f" ] && cp "$f" "$dir/$(echo "$f" | tr / _)"; done
  return 0
}
for dir in dump dump_outputs; do  # the same seeds; each target grows its own corpus
  seed "$work/$dir" "$root"/testdata/dump-small.txt "$root"/testdata/dump-legacy-nochecksum.txt \
    "$root"/testdata/corrupt/*.txt "$root"/fuzz/corpus/dump/*
done
seed "$work/imu_csv" "$root"/fuzz/corpus/imu_csv/*
head -n 41 "$root/testdata/ref/madgwick_input.csv" > "$work/imu_csv/madgwick_input_40.csv"
seed "$work/calib_json" "$root"/fuzz/corpus/calib_json/*
printf '%s\n' '{"format":"bbx-calibration","schema_version":1,"gyro":{"calibrated":true,"frame":"mpu","method":"mean","model":"bias","bias_rads":[0.01,0,0]},"accel":{"calibrated":false,"frame":"mpu","method":"","model":"","offset_mps2":[0,0,0],"matrix":[[1,0,0],[0,1,0],[0,0,1]]},"mag":{"calibrated":false,"frame":"mag","method":"","model":"","hard_iron_uT":[0,0,0],"soft_iron":[[1,0,0],[0,1,0],[0,0,1]],"field_uT":null}}' > "$work/calib_json/minimal.json"
seed "$work/scenario_json" "$root"/testdata/scenarios/*.json
seed "$work/matlab_txt"
printf '179.26\n321.78\n2148.34\n0.000061\n0.000061\n0.000061\n' > "$work/matlab_txt/calib_acel.txt"
printf '66.583\n66.71\n44.185\n' > "$work/matlab_txt/calib_giro.txt"
mkdir -p "$work/artifacts"
status=0
run() {  # run TARGET CORPUS PERCENT MAX_LEN
  local t=$(( seconds * $3 / 100 ))
  [ "$t" -ge 1 ] || t=1
  echo "== $1: ${t}s, corpus $(ls "$work/$2" | wc -l) files, -max_len=$4"
  "$build/fuzz/$1" -seed="$fuzz_seed" -max_total_time="$t" -max_len="$4" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$work/artifacts/$1-" "$work/$2" >"$work/$1.log" 2>&1 || status=$?
  grep -E "stat::number_of_executed_units|stat::average_exec_per_sec|ERROR|SUMMARY" "$work/$1.log" || true
}
run bbx_parse_fuzz dump 45 4096
run bbx_parse_outputs_fuzz dump_outputs 10 4096
run bbx_imu_csv_fuzz imu_csv 15 4096
run bbx_calib_json_fuzz calib_json 10 8192
run bbx_scenario_json_fuzz scenario_json 10 8192
run bbx_matlab_txt_fuzz matlab_txt 10 1024
if [ "$status" -ne 0 ] || [ -n "$(ls -A "$work/artifacts")" ]; then
  mkdir -p "$root/build-fuzz-artifacts"
  cp -r "$work/artifacts/." "$root/build-fuzz-artifacts/" 2>/dev/null || true
  cp "$work"/*.log "$root/build-fuzz-artifacts/"
  echo "fuzz: FAILED (status $status); artifacts in $root/build-fuzz-artifacts" >&2
  exit 1
fi
echo "fuzz: ok, ${seconds}s over 6 targets without crash, leak or sanitizer report"
