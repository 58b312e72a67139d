#!/bin/sh
# bbx-parse CLI contract (issue 2): seven outputs, SHA-256 = sha256sum of the input in the JSON
# outputs, CSV headers on line 1, exit codes.
set -eu
BIN=$1
DATA=$2
OUT=$3
rm -rf "$OUT"
mkdir -p "$OUT"
fail() { echo "FAIL: $*" >&2; exit 1; }

"$BIN" "$DATA/dump-full.txt" -o "$OUT/full" 2>"$OUT/full.stderr" || fail "dump-full exit $?"
sum=$(sha256sum "$DATA/dump-full.txt" | cut -d' ' -f1)
for f in imu.csv gps.csv poweron.json factory.json health.json events.json parse-report.json; do
  test -s "$OUT/full/$f" || fail "missing $f"
done
for f in poweron.json factory.json health.json events.json parse-report.json; do
  grep -q "$sum" "$OUT/full/$f" || fail "$f lacks input sha256 $sum"
done
sed -n 1p "$OUT/full/gps.csv" | grep -q "^index,sram_address,mpu_address," || fail "gps.csv header"
ls "$OUT/full" | grep -q partial && fail "temporary file left in the output directory"
header='index,t_s,ax_mps2,ay_mps2,az_mps2,gx_rads,gy_rads,gz_rads,mx_uT,my_uT,mz_uT,ax_raw,ay_raw,az_raw,gx_raw,gy_raw,gz_raw,mx_raw,my_raw,mz_raw,flags'
sed -n 1p "$OUT/full/imu.csv" | grep -q "^$header" || fail "imu.csv header"
grep -q "sha256 $sum" "$OUT/full.stderr" || fail "summary on stderr"

# stdin gives the same data files
"$BIN" - -o "$OUT/stdin" <"$DATA/dump-full.txt" 2>/dev/null || fail "stdin exit"
cmp -s "$OUT/full/imu.csv" "$OUT/stdin/imu.csv" || fail "stdin imu.csv differs"

rc() { set +e; "$@" >/dev/null 2>&1; r=$?; set -e; echo $r; }
[ "$(rc "$BIN" "$DATA/no-such-file" -o "$OUT/x")" = 3 ] || fail "unreadable input must exit 3"
[ "$(rc "$BIN")" = 2 ] || fail "usage error must exit 2"
[ "$(rc "$BIN" "$DATA/corrupt/not-a-dump.txt" -o "$OUT/nd")" = 4 ] || fail "not a dump must exit 4"
[ "$(rc "$BIN" "$DATA/corrupt/empty.txt" -o "$OUT/em")" = 4 ] || fail "empty must exit 4"
[ "$(rc "$BIN" "$DATA/corrupt/bad-checksum.txt" -o "$OUT/bc")" = 0 ] || fail "non-strict must exit 0"
[ "$(rc "$BIN" "$DATA/corrupt/bad-checksum.txt" -o "$OUT/bc" --strict)" = 7 ] || fail "strict must exit 7"
[ "$(rc "$BIN" "$DATA/dump-full.txt" -o "$OUT/ok" --strict)" = 0 ] || fail "clean strict must exit 0"
[ "$(rc "$BIN" "$DATA/dump-full.txt" -o /dev/null/x)" = 6 ] || fail "unwritable output must exit 6"
[ "$(rc "$BIN" --help)" = 0 ] || fail "--help must exit 0"
echo "cli contract ok"
