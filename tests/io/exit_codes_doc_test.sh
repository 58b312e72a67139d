#!/usr/bin/env bash
# docs/exit-codes.md and every tool's --help agree (issue 9, acceptance 4): each row of the
# page's table appears in each tool's --help as "CODE  NAME: MEANING", and --help lists no code
# the page lacks; every tool has --version; an unknown option exits 2 and is named.
#   exit_codes_doc_test.sh DOCS/exit-codes.md TOOL...
set -uo pipefail
doc=$1
shift
[ $# -gt 0 ] || { echo "FAIL: no tools given" >&2; exit 1; }
fail=0
bad() { echo "FAIL: $*" >&2; fail=1; }
# Rows "| 3 | unreadable input | an input cannot ... |" -> "3  unreadable input: an input cannot ..."
mapfile -t rows < <(sed -n 's/^| \([0-9][0-9]*\) | \([^|]*\) | \(.*\) |$/\1  \2: \3/p' "$doc")
[ "${#rows[@]}" -ge 7 ] || bad "$doc: expected the exit-code table, found ${#rows[@]} rows"
for tool in "$@"; do
  name=$(basename "$tool")
  help=$("$tool" --help 2>&1); rc=$?
  [ $rc -eq 0 ] || bad "$name --help exits $rc"
  for row in "${rows[@]}"; do
    grep -qxF "  $row" <<<"$help" || bad "$name --help lacks the row: $row"
  done
  listed=$(sed -n '/^Exit codes (docs\/exit-codes.md):/,/^[^ ]/p' <<<"$help" | grep -c '^  [0-9]')
  [ "$listed" -eq "${#rows[@]}" ] || bad "$name --help lists $listed codes, the page ${#rows[@]}"
  version=$("$tool" --version 2>&1); rc=$?
  [ $rc -eq 0 ] && [[ "$version" == "$name "* ]] || bad "$name --version: exit $rc, '$version'"
  msg=$("$tool" --no-such-option 2>&1 >/dev/null); rc=$?
  [ $rc -eq 2 ] || bad "$name --no-such-option exits $rc, expected 2 (usage)"
  grep -q -- "--no-such-option" <<<"$msg" || bad "$name does not name the unknown option: $msg"
  echo "ok: $name"
done
[ $fail -eq 0 ] && echo "exit codes: docs and --help of $# tools agree"
exit $fail
