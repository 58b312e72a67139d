#!/usr/bin/env bash
# Docs match outputs (issue 9): each tool runs on bundled data, and every column / key its
# reference page documents must exist in the output, and every column / key of the output must be
# documented.   docs_match_test.sh SOURCE_DIR APPS_BUILD_DIR
set -uo pipefail
src=$1 apps=$2
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
fail=0
bad() { echo "FAIL: $*" >&2; fail=1; }
same_sets() {  # same_sets WHAT DOCUMENTED ACTUAL (newline-separated names)
  local missing extra
  missing=$(comm -23 <(sort -u <<<"$2") <(sort -u <<<"$3"))
  extra=$(comm -13 <(sort -u <<<"$2") <(sort -u <<<"$3"))
  [ -z "$missing" ] || bad "$1: documented but absent: $(echo $missing)"
  [ -z "$extra" ] || bad "$1: present but undocumented: $(echo $extra)"
  [ -n "$missing$extra" ] || echo "ok: $1 ($(wc -l <<<"$3") names)"
}
dump=$src/testdata/rig/city_drive_frontal_crash/dump.txt

# bbx-fuse: the CSV header and the sidecar's top-level keys (docs/fusion.md "Output").
"$apps/bbx-fuse/bbx-fuse" "$dump" -o "$W/o.csv" 2>/dev/null || bad "bbx-fuse on the bundled dump"
"$apps/bbx-fuse/bbx-fuse" "$src/testdata/rig/simulation_1/dump.txt" --init ecompass -o "$W/e.csv" 2>/dev/null || bad "bbx-fuse --init ecompass"
doc_cols=$(grep -A2 '^CSV, one line per input sample' "$src/docs/fusion.md" | grep -o '^`[^`]*`' | tr -d '`' | tr , '\n')
same_sets "bbx-fuse CSV columns" "$doc_cols" "$(head -1 "$W/o.csv" | tr , '\n')"
# The sidecar paragraph lists top-level keys in backticks outside parentheses.
doc_keys=$(sed -n '/^Sidecar JSON (keys sorted)/,/^$/p' "$src/docs/fusion.md" | tr '\n' ' ' |
           sed 's/([^()]*)//g' | grep -o '`[a-z_0-9]*`' | tr -d '`')
same_sets "bbx-fuse sidecar keys" "$doc_keys" "$(jq -r 'keys[]' "$W/o.json" "$W/e.json" | sort -u)"

# bbx-parse: imu.csv and gps.csv columns (docs/bbx-parse.md tables; "a ... b" spans columns).
"$apps/bbx-parse/bbx-parse" "$dump" -o "$W/p" 2>/dev/null || bad "bbx-parse on the bundled dump"
for f in imu.csv gps.csv; do
  header=$(grep -v '^#' "$W/p/$f" | head -1 | tr , '\n')
  cells=$(sed -n "/^### $f/,/^### /p" "$src/docs/bbx-parse.md" | grep '^| [a-z]' | grep -v '^| column' |
          cut -d'|' -f2 | sed 's/^ *//; s/ *$//')
  doc=""
  while IFS= read -r cell; do
    if [[ "$cell" == *" ... "* ]]; then  # a span: every header column from the first to the last
      first=${cell%% ...*} last=${cell##*... }
      doc+=$(awk -v a="$first" -v b="$last" '$0==a{on=1} on{print} $0==b{on=0}' <<<"$header")$'\n'
      grep -qx "$first" <<<"$header" && grep -qx "$last" <<<"$header" || doc+="$first"$'\n'"$last"$'\n'
    else
      doc+=$(tr -d ' ' <<<"$cell" | tr , '\n')$'\n'
    fi
  done <<<"$cells"
  same_sets "bbx-parse $f columns" "$(grep -v '^$' <<<"$doc")" "$header"
done

# docs/conventions.md "Time": every column it names in backticks (time and raw-field names: index,
# *_s, raw_*, *_address; frame names like ned_from_mpu are not columns) exists in imu.csv or gps.csv.
all_cols=$( (grep -v '^#' "$W/p/imu.csv" | head -1; grep -v '^#' "$W/p/gps.csv" | head -1) | tr , '\n')
for name in $(sed -n '/^## Time$/,/^## /p' "$src/docs/conventions.md" | grep -oE '`(index|[a-z_]*_s|raw_[a-z_]*|[a-z_]*_address)`' | tr -d '`' | sort -u); do
  grep -qx "$name" <<<"$all_cols" || bad "docs/conventions.md 'Time' names \`$name\`, which no output has"
done
echo "ok: docs/conventions.md 'Time' column names"
exit $fail
