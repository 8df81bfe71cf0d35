#!/usr/bin/env bash
# Guard: fails when a tracked file (code, tests, docs, help texts, scripts) reads or cites material that lies
# outside the repository (the sibling folder of reference notes and its files) or a tracker item instead of a
# document section. This file is the only one allowed to name the patterns.
# Usage: standalone_guard.sh SOURCE_DIR
set -u
src=${1:?usage: standalone_guard.sh SOURCE_DIR}
cd "$src" || exit 2
self=tests/repo/standalone_guard.sh
# The patterns are assembled from pieces so that this file does not match them itself either.
dot='\.'
outside="${dot}${dot}/shared|VTG_SHARED_DIR|formulas${dot}md|STYLE${dot}md|paper-redacted"
tracker='\bissues? #?[0-9]'
pass=0; fail=0
report() { # $1 = label, $2 = file of hits
  if [ -s "$2" ]; then
    echo "FAIL: $1 ($(wc -l < "$2") lines):"; head -n 40 "$2"; fail=$((fail+1))
  else
    echo "PASS: $1"; pass=$((pass+1))
  fi
}
hits=$(mktemp); trap 'rm -f "$hits"' EXIT
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  search() { git grep -nIE "$@" -- . ":(exclude)$self"; }
  echo "searching the tracked files of $src"
else
  search() { grep -rnIE "$@" --exclude-dir='build*' --exclude-dir=.git --exclude-dir=__pycache__ . | grep -v "^\./$self:"; }
  echo "not a git checkout: searching every file under $src"
fi
search "$outside" > "$hits"
report "no file reads or cites the reference folder beside the repository or its files" "$hits"
search -i "$tracker" > "$hits"
report "no tracker references (issue N): cite the document section instead" "$hits"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
