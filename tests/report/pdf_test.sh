#!/usr/bin/env bash
# The PDF step (ctest report.pdf; docs/bbx-report.md "PDF"): bbx-report with headless Chromium
# writes report.pdf; it has A4 pages and one event section per event (pdftotext finds each event's
# heading exactly once), and pdftoppm renders its first event page (kept for inspection).
#   pdf_test.sh BBX_REPORT DUMP FACTORY_DUMP WORKDIR EVENTS
set -euo pipefail
tool=$1 dump=$2 factory=$3 work=$4 events=$5
[ -x /usr/bin/chromium ] || { echo "chromium not installed (scripts/install-deps.sh)"; exit 1; }
rm -rf "$work" && mkdir -p "$work"
"$tool" "$dump" --factory "$factory" --date 2026-12-16 -o "$work/out" -q
pdf="$work/out/report.pdf"
head -c 5 "$pdf" | grep -q '%PDF-'
pages=$(pdfinfo "$pdf" | awk '/^Pages:/ {print $2}')
size=$(pdfinfo "$pdf" | awk '/^Page size:/ {print $3 "x" $5}')
case "$size" in 59[45]*x84[12]*) ;; *) echo "FAIL page size $size pt is not A4"; exit 1 ;; esac
pdftotext -layout "$pdf" "$work/report.txt"
for i in $(seq 1 "$events"); do
  c=$(grep -cP "^\f? *4\.$i Event $i\b" "$work/report.txt" || true)
  [ "$c" -eq 1 ] || { echo "FAIL event $i heading found $c times"; exit 1; }
done
extra=$(grep -cP "^\f? *4\.$((events + 1)) Event" "$work/report.txt" || true)
[ "$extra" -eq 0 ] || { echo "FAIL more event sections than $events"; exit 1; }
page=$(awk -v ev="4.1 Event 1" 'BEGIN{p=1} /\f/{p+=gsub(/\f/,"")} index($0, ev){print p; exit}' "$work/report.txt")
pdftoppm -png -r 60 -f "${page:-1}" -l "${page:-1}" "$pdf" "$work/event-page"
echo "report.pdf: $pages A4 pages, $events event section(s); event page ${page:-1} rendered to $work/event-page-*.png"
