#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Regenerates testdata/rig/: one folder per bundled scenario with the dump the firmware prints on
# the rig (dump.txt), what the virtual chips latched at every tick (mpu_log.csv, mag_log.csv, in
# scenario time), the scenario's truth from bbx-sim (sim.json: seed, true errors, crash truth) and
# the command used (command.txt). The per-tick motion truth is not stored (megabytes per run):
# `bbx-sim <scenario> --truth truth.csv --samples s.csv` regenerates it exactly from scenario and
# seed. Deterministic: the same ELF, scenario and seed give the same bytes. Run through CMake,
# which builds everything first:
#   cmake --build <build-dir> --target rig-testdata
# or by hand: regen-testdata.sh BBX_RIG BBX_SIM FIRMWARE_ELF REPO_DIR [scenario-name...]
set -euo pipefail
rig=$1 sim=$2 elf=$3 repo=$4
shift 4
out_root=$repo/testdata/rig
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# name | scenario file | extra bbx-rig options (console input on top of the scenario's events)
table() {
  cat <<TABLE
e2e_short_crash|firmware/sim/tests/scenarios/e2e_short_crash.json|
factory_calibration|testdata/scenarios/factory_calibration.json|
simulation_1|testdata/scenarios/simulation_1.json|--serial 0.2:M1\\n
simulation_2|testdata/scenarios/simulation_2.json|--serial 0.2:R0\\n --serial 91:x
city_drive_frontal_crash|testdata/scenarios/city_drive_frontal_crash.json|
side_impact|testdata/scenarios/side_impact.json|
rollover|testdata/scenarios/rollover.json|--serial 27:x
rear_impact_stopped|testdata/scenarios/rear_impact_stopped.json|
oblique_impact|testdata/scenarios/oblique_impact.json|
two_events|testdata/scenarios/two_events.json|
bump_below_threshold|testdata/scenarios/bump_below_threshold.json|
unusual_mounting|testdata/scenarios/unusual_mounting.json|
nav_launch_0_100|testdata/scenarios/nav_launch_0_100.json|--serial 55:x
nav_hard_braking|testdata/scenarios/nav_hard_braking.json|--serial 46:x
nav_roundabout|testdata/scenarios/nav_roundabout.json|--serial 51:x
nav_hill_climb|testdata/scenarios/nav_hill_climb.json|--serial 72:x
nav_gps_outage_turn|testdata/scenarios/nav_gps_outage_turn.json|--serial 55:x
TABLE
}

table | while IFS='|' read -r name scenario extra; do
  if [ $# -gt 0 ] && [[ " $* " != *" $name "* ]]; then continue; fi
  dir=$out_root/$name
  mkdir -p "$dir"
  # shellcheck disable=SC2086  # extra is a list of options
  "$rig" --elf "$elf" --scenario "$repo/$scenario" $extra -o "$dir/dump.txt" \
    --mpu-log "$dir/mpu_log.csv" --mag-log "$dir/mag_log.csv" --report "$work/$name.json"
  "$sim" "$repo/$scenario" --truth "$work/$name.truth.csv" --samples "$work/$name.samples.csv" \
    --sim-json "$dir/sim.json"
  printf '%s\n' "bbx-rig --elf firmware/build/blackbox.elf --scenario $scenario $extra" > "$dir/command.txt"
  echo "rig-testdata: $name done"
done
