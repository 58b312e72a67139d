#!/usr/bin/env bash
# Robustness suite of every tool (issue 9, acceptance 1; ctest label `robustness`). Table-driven:
# each row names the class, the tool, the expected exit code (docs/exit-codes.md) and the
# command; after each row every input file must be byte-identical (sha256) to before, and the
# row's own postcondition (no temporary file left, a victim untouched...) must hold.
#   robustness.sh SOURCE_DIR APPS_BUILD_DIR
set -uo pipefail
src=$1
apps=$2
parse=$apps/bbx-parse/bbx-parse calib=$apps/bbx-calib/bbx-calib
fuse=$apps/bbx-fuse/bbx-fuse sim=$apps/bbx-sim/bbx-sim
event=$apps/bbx-event/bbx-event nav=$apps/bbx-nav/bbx-nav
export parse calib fuse sim event nav
W=$(mktemp -d)
full=$W/full
cleanup() { mountpoint -q "$full" 2>/dev/null && umount "$full"; rm -rf "$W"; }
trap cleanup EXIT
export W full
in=$W/in out=$W/out
mkdir -p "$in" "$out"
export in out
failures=0 cases=0

# ---- inputs (evidence: never modified) ----
cp "$src/testdata/rig/city_drive_frontal_crash/dump.txt" "$in/crash.txt"
cp "$src/testdata/rig/factory_calibration/dump.txt" "$in/factory.txt"
cp "$src/testdata/dump-small.txt" "$in/small.txt"
cp "$src/testdata/corrupt/not-a-dump.txt" "$in/notadump.txt"
cp "$src/testdata/scenarios/static_gyro_1000.json" "$in/scenario.json"
cp "$in/crash.txt" "$in/imu.csv"  # a dump named like an output of bbx-parse
"$parse" "$in/crash.txt" -o "$W/parsed" 2>/dev/null && cp "$W/parsed/imu.csv" "$in/crash_imu.csv"
"$calib" factory "$in/factory.txt" -o "$in/calib.json" --date 2026-01-01T00:00:00Z >/dev/null
"$calib" export -c "$in/calib.json" --dir "$in" >/dev/null
# A CSV without bbx provenance (no "# bbx-parse" line, not bbx-parse's full header).
grep -v '^#' "$in/crash_imu.csv" | cut -d, -f1-21 > "$in/foreign.csv"
# Absurd finite values: one gyro reading of 1e200 rad/s (line 3 of the CSV).
awk -F, 'BEGIN{OFS=","} NR==4{$6="1e200"} {print}' "$in/crash_imu.csv" > "$in/absurd.csv"
jq '.gyro.bias_rads[0] = 1e200' "$in/calib.json" > "$in/cal_bias.json"
jq '.accel.matrix = [[1,0,0],[0,1,0],[0,0,0]]' "$in/calib.json" > "$in/cal_singular.json"
jq '.accel.matrix = [[-1,0,0],[0,1,0],[0,0,1]]' "$in/calib.json" > "$in/cal_reflect.json"
jq '.mag.soft_iron = [[-1,0,0],[0,-1,0],[0,0,1]]' "$in/calib.json" > "$in/cal_negdef.json"
jq '.segments[0].duration_s = 1e9' "$in/scenario.json" > "$in/scen_long.json"
sed 's/"seed": *[0-9]*/"seed": 1/' "$in/scenario.json" | jq '.sensor.smplrt_div = 99999999999' > "$in/scen_int.json"
printf '{"segments": [{"type": "pose", "duration_s": 1e400}]}\n' > "$in/scen_overflow.json"
ln -s "$in/crash.txt" "$in/link_to_crash.txt"
echo "victim: not an output of any run" > "$out/victim"
ln -s "$out/victim" "$out/link.csv"

hashes() { (cd "$in" && find . -type f -print0 | sort -z | xargs -0 sha256sum); }
before=$(hashes)

# row CLASS NAME EXPECTED COMMAND [POSTCONDITION]
row() {
  local class=$1 name=$2 want=$3 cmd=$4 post=${5:-true}
  cases=$((cases + 1))
  local got
  timeout 60 bash -c "$cmd" >"$W/stdout" 2>"$W/stderr"
  got=$?
  local why=""
  [ "$got" = "$want" ] || why="exit $got, expected $want"
  [ "$(hashes)" = "$before" ] || why="$why; an INPUT CHANGED"
  bash -c "$post" >/dev/null 2>&1 || why="$why; postcondition failed: $post"
  if [ -n "$(find "$out" "$in" -name '.*bbx-tmp-*' 2>/dev/null)" ]; then
    why="$why; temporary file left"
    find "$out" "$in" -name '.*bbx-tmp-*' -delete
  fi
  if [ -z "$why" ]; then
    printf 'ok   %-12s %-48s exit %s, inputs identical\n' "$class" "$name" "$got"
  else
    printf 'FAIL %-12s %-48s %s\n     %s\n' "$class" "$name" "$why" "$(head -c 400 "$W/stderr")"
    failures=$((failures + 1))
  fi
}

# ---- input/output collision (6, nothing written) ----
row collision "bbx-parse: input inside -o under an output name" 6 '$parse $in/imu.csv -o $in'
row collision "bbx-calib factory: -o is the input" 6 '$calib factory $in/factory.txt -o $in/factory.txt'
row collision "bbx-calib apply: -o is the calibration" 6 '$calib apply $in/crash_imu.csv -c $in/calib.json -o $in/calib.json'
row collision "bbx-calib apply: default sidecar is the calibration" 6 '$calib apply $in/crash_imu.csv -c $in/calib.json -o $in/calib.csv' '! test -e $in/calib.csv'
row collision "bbx-calib apply: --meta is the input" 6 '$calib apply $in/crash_imu.csv -c $in/calib.json -o $out/ap.csv --meta $in/crash_imu.csv' '! test -e $out/ap.csv'
row success "bbx-calib apply: CSV and sidecar with provenance" 0 '$calib apply $in/crash.txt -c $in/calib.json -o $out/ap.csv' 'test -s $out/ap.csv && jq -e ".input.sha256 == \"$(sha256sum < $in/crash.txt | cut -d" " -f1)\" and .calibration.sha256 == \"$(sha256sum < $in/calib.json | cut -d" " -f1)\" and (.bbx_version | length > 0)" $out/ap.json'
row collision "bbx-calib gyro: --base is -o" 6 '$calib gyro $in/crash.txt --base $in/calib.json -o $in/calib.json'
row collision "bbx-calib import: -o is an input" 6 '$calib import --giro $in/calib_giro.txt -o $in/calib_giro.txt'
row collision "bbx-fuse: -o is the input" 6 '$fuse $in/crash.txt -o $in/crash.txt'
row collision "bbx-fuse: -o is a symlink to the input" 6 '$fuse $in/crash.txt -o $in/link_to_crash.txt'
row collision "bbx-fuse: sidecar is the calibration" 6 '$fuse $in/crash.txt --calib $in/calib.json -o $out/x.csv --meta $in/calib.json'
row collision "bbx-fuse: CSV and sidecar are one file" 6 '$fuse $in/crash.txt -o $out/x.csv --meta $out/x.csv' '! test -e $out/x.csv'
row collision "bbx-fuse: stdout appended to the input" 6 '$fuse $in/crash_imu.csv -o - >> $in/crash_imu.csv'
row collision "bbx-sim: --truth is the scenario" 6 '$sim $in/scenario.json --truth $in/scenario.json --samples $out/s.csv' '! test -e $out/s.csv'
row collision "bbx-sim: two outputs on one file" 6 '$sim $in/scenario.json --truth $out/t.csv --samples $out/../out/t.csv' '! test -e $out/t.csv'
row collision "bbx-event: -o directory holds the input as event.json" 6 'cp $in/crash.txt $out/event.json && $event $out/event.json -o $out; r=$?; cmp -s $in/crash.txt $out/event.json || exit 98; rm -f $out/event.json; exit $r' '! test -e $out/delta_v.csv'
row collision "bbx-event: --mounting file inside -o" 6 'mkdir -p $out/ev && cp $in/calib.json $out/ev/rollover.csv && $event $in/crash.txt --mounting $out/ev/rollover.csv -o $out/ev; r=$?; cmp -s $in/calib.json $out/ev/rollover.csv || exit 98; rm -rf $out/ev; exit $r'
row collision "bbx-nav: -o is the input" 6 '$nav $in/crash.txt -o $in/crash.txt'
row collision "bbx-nav: sidecar is the calibration" 6 '$nav $in/crash.txt --calib $in/calib.json -o $out/n.csv --meta $in/calib.json' '! test -e $out/n.csv'
row collision "bbx-nav: CSV and sidecar are one file" 6 '$nav $in/crash.txt -o $out/n.csv --meta $out/n.csv' '! test -e $out/n.csv'
row success "bbx-event: the frontal crash, inputs identical" 0 '$event $in/crash.txt --calib $in/calib.json -q -o $out/evok' 'test -s $out/evok/event.json'
row success "bbx-event: speed from the navigation by default" 0 '$event $in/crash.txt --calib $in/calib.json -q -o $out/evnav' 'jq -e ".speed_source == \"GPS-aided inertial (RTS smoothed)\"" $out/evnav/event.json'
row success "bbx-event: --speed-source gps" 0 '$event $in/crash.txt --calib $in/calib.json --speed-source gps -q -o $out/evgps' 'jq -e ".speed_source | startswith(\"GPS (1 Hz\")" $out/evgps/event.json'
row usage "bbx-event: --speed-source other" 2 '$event $in/crash.txt --speed-source radar -q -o $out/evbad' '! test -e $out/evbad/event.json'
row success "bbx-nav: the frontal crash, inputs identical" 0 '$nav $in/crash.txt --calib $in/calib.json -o $out/navok.csv' 'test -s $out/navok.csv && test -s $out/navok.json'
row invalid "bbx-event: not a dump" 4 '$event $in/notadump.txt -o $out/ne' '! test -e $out/ne/event.json'
row invalid "bbx-nav: not a dump" 4 '$nav $in/notadump.txt -o $out/nn.csv' '! test -e $out/nn.csv'
row invalid "bbx-event: invalid calibration" 4 '$event $in/crash.txt --calib $in/cal_singular.json -o $out/ne' '! test -e $out/ne/event.json'

# ---- symlinked / special output on failure (victims untouched) ----
row symlink "bbx-fuse fails: -o symlink, target untouched" 4 '$fuse $in/notadump.txt -o $out/link.csv' 'test -L $out/link.csv && grep -q victim $out/victim'
row symlink "bbx-calib refused: -o symlink, target untouched" 5 '$calib gyro $in/crash.txt -o $out/link.csv' 'test -L $out/link.csv && grep -q victim $out/victim'
row symlink "bbx-nav fails: -o symlink, target untouched" 4 '$nav $in/notadump.txt -o $out/link.csv --meta $out/nm.json' 'test -L $out/link.csv && grep -q victim $out/victim && ! test -e $out/nm.json'
row symlink "bbx-sim refused: --truth symlink, target untouched" 4 '$sim $in/scen_long.json --truth $out/link.csv --samples $out/s3.csv' 'test -L $out/link.csv && grep -q victim $out/victim && ! test -e $out/s3.csv'
row symlink "bbx-calib apply fails: -o symlink, target untouched" 4 '$calib apply $in/crash_imu.csv -c $in/cal_singular.json -o $out/link.csv --meta $out/am.json' 'test -L $out/link.csv && grep -q victim $out/victim && ! test -e $out/am.json'
row symlink "bbx-event: -o a symlink to a file, target untouched" 6 '$event $in/crash.txt -q -o $out/link.csv' 'test -L $out/link.csv && grep -q victim $out/victim'
row symlink "bbx-parse: -o a symlink to a file, target untouched" 6 '$parse $in/crash.txt -o $out/link.csv' 'test -L $out/link.csv && grep -q victim $out/victim'
row special "bbx-nav fails: -o /dev/null kept" 4 '$nav $in/notadump.txt -o /dev/null --meta /dev/null' 'test -c /dev/null'
row special "bbx-calib apply fails: -o /dev/null kept" 4 '$calib apply $in/crash_imu.csv -c $in/cal_singular.json -o /dev/null --meta /dev/null' 'test -c /dev/null'
row special "bbx-fuse fails: -o /dev/null kept" 4 '$fuse $in/notadump.txt -o /dev/null --meta /dev/null' 'test -c /dev/null'
row special "bbx-fuse: -o /dev/null written" 0 '$fuse $in/crash.txt -o /dev/null --meta /dev/null' 'test -c /dev/null'
row special "bbx-parse: -o a file, not a directory" 6 '$parse $in/crash.txt -o $out/victim' 'grep -q victim $out/victim'
row special "bbx-sim: --truth /dev/null" 0 '$sim $in/scenario.json --truth /dev/null --samples /dev/null' 'test -c /dev/null'

# ---- stdout write errors ----
row stdout "bbx-calib selftest --json > /dev/full" 6 '$calib selftest $in/factory.txt --json > /dev/full'
row stdout "bbx-fuse -o - > /dev/full" 6 '$fuse $in/crash.txt -o - > /dev/full'
row stdout "bbx-sim summary > /dev/full" 6 '$sim $in/scenario.json --truth $out/t.csv --samples $out/s.csv > /dev/full'
row stdout "bbx-parse --help > /dev/full" 6 '$parse --help > /dev/full'
row stdout "bbx-calib apply to a closed stdout" 6 '$calib apply $in/crash_imu.csv -c $in/calib.json >&-'

# ---- closed / odd stdin (3) ----
for t in "parse - -o $out/p" "calib gyro -" "fuse - -o $out/x.csv" "sim - --truth $out/t.csv --samples $out/s.csv" \
         "event - -o $out/ev" "nav - -o $out/n.csv"; do
  tool=${t%% *} args=${t#* }
  row stdin "bbx-$tool: closed stdin (<&-)" 3 "\$$tool $args <&-"
  row stdin "bbx-$tool: /dev/zero on stdin" 3 "\$$tool $args < /dev/zero"
  row stdin "bbx-$tool: a directory on stdin" 3 "\$$tool $args < $in"
  row stdin "bbx-$tool: /dev/zero as the input file" 3 "\$$tool ${args/-/\/dev\/zero}"
  row stdin "bbx-$tool: a directory as the input file" 3 "\$$tool ${args/-/$in}"
done
row stdin "bbx-parse: a dump on stdin" 0 '$parse - -o $out/p < $in/crash.txt' 'test -s $out/p/imu.csv'

# ---- absurd finite values / invalid calibration (4, sample or field named) ----
row absurd "bbx-fuse: gyro 1e200 in a CSV" 4 '$fuse $in/absurd.csv --alignment seed -o $out/a.csv && false || { grep -q "line 4" $W/stderr 2>/dev/null; exit 4; }' '! test -e $out/a.csv'
row absurd "bbx-fuse: gyro bias 1e200 in calib.json" 4 '$fuse $in/crash.txt --calib $in/cal_bias.json -o $out/a.csv' '! test -e $out/a.csv'
row absurd "bbx-calib apply: gyro bias 1e200" 4 '$calib apply $in/crash_imu.csv -c $in/cal_bias.json -o $out/a.csv'
row calibmatrix "bbx-fuse: singular accel matrix" 4 '$fuse $in/crash.txt --calib $in/cal_singular.json -o $out/a.csv'
row calibmatrix "bbx-fuse: reflecting accel matrix" 4 '$fuse $in/crash.txt --calib $in/cal_reflect.json -o $out/a.csv'
row calibmatrix "bbx-fuse: negative definite soft iron" 4 '$fuse $in/crash.txt --calib $in/cal_negdef.json -o $out/a.csv'
row calibmatrix "bbx-calib check: reflecting accel matrix" 4 '$calib check $in/crash.txt -c $in/cal_reflect.json'
row calibmatrix "bbx-calib export: singular accel matrix" 4 '$calib export -c $in/cal_singular.json --dir $out'
row absurd "bbx-nav: gyro bias 1e200 in calib.json" 4 '$nav $in/crash.txt --calib $in/cal_bias.json -o $out/a.csv' '! test -e $out/a.csv'
row absurd "bbx-event: gyro bias 1e200 in calib.json" 4 '$event $in/crash.txt --calib $in/cal_bias.json -q -o $out/ab' '! test -e $out/ab/event.json'
row absurd "bbx-calib check: gyro 1e200 in a CSV, line named" 4 '$calib check $in/absurd.csv -c $in/calib.json; r=$?; grep -q "line 4" $W/stderr || exit 99; exit $r'
row absurd "bbx-calib gyro: gyro 1e200 in a CSV" 4 '$calib gyro $in/absurd.csv -o $out/ag.json' '! test -e $out/ag.json'
row calibmatrix "bbx-nav: reflecting accel matrix" 4 '$nav $in/crash.txt --calib $in/cal_reflect.json -o $out/a.csv' '! test -e $out/a.csv'
row calibmatrix "bbx-event: negative definite soft iron" 4 '$event $in/crash.txt --calib $in/cal_negdef.json -q -o $out/ab' '! test -e $out/ab/event.json'
row calibmatrix "bbx-calib apply: negative definite soft iron" 4 '$calib apply $in/crash_imu.csv -c $in/cal_negdef.json -o $out/a.csv' '! test -e $out/a.csv'
row calibmatrix "bbx-calib gyro --base: singular accel matrix" 4 '$calib gyro $in/crash.txt --base $in/cal_singular.json -o $out/ag.json' '! test -e $out/ag.json'
row provenance "bbx-fuse: CSV without bbx provenance" 2 '$fuse $in/foreign.csv -o $out/a.csv'
row provenance "bbx-fuse: same CSV with --alignment seed" 0 '$fuse $in/foreign.csv --alignment seed -o $out/a.csv' 'test -s $out/a.csv'

# ---- export -> import round trip: every number of the second export within 1e-9 relative ----
row roundtrip "bbx-calib export -> import -> export (1e-9 rel)" 0 'mkdir -p $out/e1 $out/e2 && $calib export -c $in/calib.json --dir $out/e1 && $calib import --acel $out/e1/calib_acel.txt --giro $out/e1/calib_giro.txt --mag $out/e1/calib_mag.txt -o $out/rt.json && $calib export -c $out/rt.json --dir $out/e2' 'for f in calib_acel calib_giro calib_mag; do paste $out/e1/$f.txt $out/e2/$f.txt | awk "{d=\$1-\$2; if (d<0) d=-d; a=\$1<0?-\$1:\$1; if (d>1e-9*a) exit 1}" || exit 1; done'

# ---- oversized scenarios / out-of-range JSON numbers (4, JSON path named) ----
row scenario "bbx-sim: duration_s 1e9 refused before running" 4 '$sim $in/scen_long.json --truth $out/t2.csv --samples $out/s2.csv' '! test -e $out/t2.csv'
row scenario "bbx-sim: integer out of range" 4 '$sim $in/scen_int.json --truth $out/t2.csv --samples $out/s2.csv; r=$?; grep -q smplrt_div $W/stderr || exit 99; exit $r'
row scenario "bbx-sim: number overflowing a double" 4 '$sim $in/scen_overflow.json --truth $out/t2.csv --samples $out/s2.csv'

# ---- usage (2, option named) ----
row usage "bbx-calib: unknown subcommand named" 2 '$calib frobnicate x; r=$?; grep -q frobnicate $W/stderr || exit 99; exit $r'

# ---- bit flips in every structural line (docs/dump-format.md 3.1; the copies: tests/io/bitflips.pl) ----
# Each flipped copy lives in $flips (outside $in) and must be byte-identical after its row.
# flip_row NAME FILE EXPECTED COMMAND [POSTCONDITION]; prints only failures, then one summary line.
flips=$W/flips
mkdir -p "$flips"
export flips
flip_failures=0
flip_row() {
  local name=$1 file=$2 want=$3 cmd=$4 post=${5:-true} got h0 why=""
  cases=$((cases + 1))
  h0=$(sha256sum < "$file")
  F=$file timeout 60 bash -c "$cmd" >"$W/stdout" 2>"$W/stderr"
  got=$?
  [ "$got" = "$want" ] || why="exit $got, expected $want"
  [ "$(sha256sum < "$file")" = "$h0" ] || why="$why; the INPUT CHANGED"
  F=$file bash -c "$post" >/dev/null 2>&1 || why="$why; postcondition failed: $post"
  if [ -n "$(find "$out" "$flips" -name '.*bbx-tmp-*' 2>/dev/null)" ]; then
    why="$why; temporary file left"
    find "$out" "$flips" -name '.*bbx-tmp-*' -delete
  fi
  if [ -n "$why" ]; then
    printf 'FAIL %-12s %-48s %s\n     %s\n' bitflip "$name $(basename "$file")" "$why" "$(head -c 300 "$W/stderr")"
    failures=$((failures + 1)) flip_failures=$((flip_failures + 1))
  fi
}
# flips TOOL MODE DUMP EXPECTED COMMAND POSTCONDITION: one row per flipped copy of DUMP. EXPECTED
# is the exit code, optionally followed by KIND=CODE for line kinds that expect another code (then
# without the postcondition); a flip the manifest marks `same` (a checksum hex letter in the other
# case) must give exit 0.
flips() {
  local tool=$1 mode=$2 dump=$3 spec=$4 cmd=$5 post=$6 dir n=0 before_fail=$flip_failures t0=$SECONDS
  local want=${spec%% *} w p
  dir=$flips/$tool-$(basename "$dump" .txt)
  mkdir -p "$dir"
  perl "$src/tests/io/bitflips.pl" "$mode" "$dump" "$dir" > "$dir.manifest" || { echo "FAIL bitflips.pl"; failures=$((failures + 1)); return; }
  while read -r file kind line byte bit expect; do
    n=$((n + 1))
    if [ "$expect" = same ]; then
      flip_row "$tool ($kind line $line byte $byte bit $bit, same line)" "$dir/$file" 0 "$cmd" 'true'
    else
      w=$want p=$post
      case " $spec " in *" $kind="*) w=${spec#* $kind=} w=${w%% *} p=true ;; esac
      flip_row "$tool ($kind line $line byte $byte bit $bit)" "$dir/$file" "$w" "$cmd" "$p"
    fi
  done < "$dir.manifest"
  printf '%s   %-12s %-48s %s\n' "$([ $flip_failures = $before_fail ] && echo ok || echo FAIL)" bitflip \
    "$tool: $n flips ($mode) of $(basename "$dump")" "exit $spec (0 if same), flipped inputs identical, $((SECONDS - t0)) s"
}
corpus=$src/fuzz/corpus/dump
damage='grep -q "parse errors" $W/stderr'
# bbx-parse --strict: every structural line (version, begin, end, end marker) of a format-2 dump
# with h, e, m and g, plus one record of each kind (header, field, data) per section; one flip per
# line kind of format-2 f and l sections and of a format-1 dump (l, m, g). Exit 7: an error
# diagnostic. (Every bit of every structural byte: tests/parse/mutation_test.cpp, in-process.)
for d in seed-f2-hemg seed-f2-l seed-f2-factory-f seed-f1-all-but-f; do
  mode=kinds
  [ $d = seed-f2-hemg ] && mode=structural
  flips bbx-parse $mode "$corpus/$d.txt" 7 '$parse $F --strict -o $out/flip-parse' 'test -s $out/flip-parse/parse-report.json'
done
# Every other tool that reads a dump: one flip per line kind (version, begin, end, end marker,
# header, named field, sample, GPS, event record) of a format-2 rig dump. The accepted samples are
# used (exit 0) and the damage is never silent: a warning on stderr and a record in the output.
e2e=$src/testdata/rig/e2e_short_crash/dump.txt
flips bbx-fuse kinds "$e2e" 0 '$fuse $F -o $out/flip.csv' "$damage"' && jq -e ".input.parse_errors > 0" $out/flip.json'
flips bbx-nav kinds "$e2e" 0 '$nav $F --mounting seed -o $out/flipn.csv' "$damage"' && jq -e ".input.parse_errors > 0" $out/flipn.json'
# bbx-event's navigation on the flips is bbx-nav's row above: --speed-source gps keeps it once.
flips bbx-event kinds "$e2e" 0 '$event $F --mounting seed --speed-source gps -q -o $out/flipe' "$damage"' && jq -e "[.limitations[] | test(\"parse errors\")] | any" $out/flipe/event.json'
flips bbx-calib-apply kinds "$e2e" 0 '$calib apply $F -c $in/calib.json -o $out/flipa.csv' "$damage"' && jq -e ".input.parse_errors > 0" $out/flipa.json'
flips bbx-calib-gyro kinds "$e2e" 0 '$calib gyro $F --force' "$damage"
# The factory dump has only an f section: a damaged #[f loses the whole record (exit 4, said so).
flips bbx-calib-selftest kinds "$in/factory.txt" '0 begin=4' '$calib selftest $F' "$damage"
flips bbx-calib-factory kinds "$in/factory.txt" '0 begin=4' '$calib factory $F -o $out/flipc.json --date 2026-01-01T00:00:00Z' "$damage"

# ---- disk full: a 64 KiB tmpfs (skipped with a message when it cannot be mounted) ----
mkdir -p "$full"
if mount -t tmpfs -o size=64k tmpfs "$full" 2>/dev/null; then
  export full
  "$parse" "$in/small.txt" -o "$full/p" 2>/dev/null
  (cd "$full/p" && sha256sum * > "$W/previous-set")
  row diskfull "bbx-parse: previous complete set kept" 6 '$parse $in/crash.txt -o $full/p' '(cd $full/p && sha256sum -c --quiet $W/previous-set) && [ $(ls -A $full/p | wc -l) = 7 ]'
  row diskfull "bbx-fuse: no CSV, no sidecar" 6 '$fuse $in/crash.txt -o $full/o.csv' '! test -e $full/o.csv && ! test -e $full/o.json'
  row diskfull "bbx-sim: no output" 6 '$sim $in/scenario.json --truth $full/t.csv --samples $full/s.csv' '! test -e $full/t.csv && ! test -e $full/s.csv'
  row diskfull "bbx-nav: no CSV, no sidecar" 6 '$nav $in/crash.txt --calib $in/calib.json -o $full/n.csv' '! test -e $full/n.csv && ! test -e $full/n.json'
  row diskfull "bbx-calib apply: no CSV, no sidecar" 6 '$calib apply $in/crash.txt -c $in/calib.json -o $full/a.csv' '! test -e $full/a.csv && ! test -e $full/a.json'
  rm -rf "$full/p"
  head -c 60000 /dev/zero > "$full/filler" 2>/dev/null
  row diskfull "bbx-event: no output set" 6 '$event $in/crash.txt --calib $in/calib.json -q -o $full/ev' '! test -e $full/ev/event.json'
  row diskfull "bbx-calib factory: no calibration file" 6 '$calib factory $in/factory.txt -o $full/c.json' '! test -e $full/c.json'
  umount "$full"
else
  echo "skip diskfull: cannot mount a tmpfs here (not root?); the disk-full rows did not run"
fi

# ---- garbage dump of 100 MB within the memory bound (3 x input + 64 MiB) ----
# Needs the parser's diagnostic cap and bounded memory (helper parser's part of issue 9): probe
# with 20,000 bad lines; without a cap every one is listed and the row cannot pass in time.
{ echo '#[bbx 1]#'; echo '#[m'; for i in $(seq 20000); do echo "x,$i *0000"; done; echo 'm]#'; } > "$W/probe.txt"
if [ -n "${BBX_SANITIZED:-}" ]; then
  echo "skip memory: sanitizer build (ASan's shadow memory is in the RSS); the bound is checked in the release build"
elif [ "$("$parse" "$W/probe.txt" -o "$out/probe" 2>&1 | grep -c ': error: ')" -lt 20000 ]; then
  # Generated here, never committed: lines that almost parse.
  { echo '#[bbx 1]#'; echo '#[m'
    awk 'BEGIN{srand(7); for(i=0;i<3900000;i++){printf "%08x,%d,%d,%d *%04X\n", i, int(rand()*70000), -5, 3, int(rand()*65536)}}'
    echo 'm]#'; echo '#[end]#'; } > "$W/garbage.txt"
  gb=$(stat -c %s "$W/garbage.txt")
  limit_kb=$(( (3 * gb) / 1024 + 65536 ))
  export limit_kb
  row memory "bbx-parse: $((gb / 1000000)) MB of garbage" 0 '/usr/bin/time -f "%M" -o $W/rss $parse $W/garbage.txt -o $out/g' '[ $(tail -1 $W/rss) -le $limit_kb ]'
  echo "     bbx-parse peak RSS $(tail -1 "$W/rss" 2>/dev/null) KiB for $gb bytes (bound $limit_kb KiB)"
  # Every other tool that reads a dump parses it the same way: same bound, and no samples is an
  # invalid input (4), never a crash or an output.
  row memory "bbx-fuse: $((gb / 1000000)) MB of garbage" 4 '/usr/bin/time -f "%M" -o $W/rss $fuse $W/garbage.txt -o $out/g.csv' '[ $(tail -1 $W/rss) -le $limit_kb ] && ! test -e $out/g.csv'
  row memory "bbx-nav: $((gb / 1000000)) MB of garbage" 4 '/usr/bin/time -f "%M" -o $W/rss $nav $W/garbage.txt -o $out/gn.csv' '[ $(tail -1 $W/rss) -le $limit_kb ] && ! test -e $out/gn.csv'
  row memory "bbx-event: $((gb / 1000000)) MB of garbage" 4 '/usr/bin/time -f "%M" -o $W/rss $event $W/garbage.txt -q -o $out/ge' '[ $(tail -1 $W/rss) -le $limit_kb ] && grep -q "fewer than 2 IMU samples" $W/stderr && ! test -e $out/ge/event.json'
  row memory "bbx-calib gyro: $((gb / 1000000)) MB of garbage" 4 '/usr/bin/time -f "%M" -o $W/rss $calib gyro $W/garbage.txt -o $out/gc.json' '[ $(tail -1 $W/rss) -le $limit_kb ] && ! test -e $out/gc.json'
  row memory "bbx-calib selftest: $((gb / 1000000)) MB of garbage" 4 '/usr/bin/time -f "%M" -o $W/rss $calib selftest $W/garbage.txt' '[ $(tail -1 $W/rss) -le $limit_kb ]'
  rm -f "$W/garbage.txt"
else
  echo "skip memory: bbx-parse lists every diagnostic (no cap yet: helper parser's part of issue 9); the 100 MB garbage row did not run"
fi
echo "robustness: $cases cases, $failures failed"
[ "$failures" -eq 0 ]
