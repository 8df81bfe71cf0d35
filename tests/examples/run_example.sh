#!/usr/bin/env bash
# Run an example program in a fresh directory and compare its output with its answer file
# (tests/examples/compare_answer.py). Usage: run_example.sh PYTHON PROGRAM ANSWER WORKDIR [ARGS...]
set -u
python=$1; prog=$2; answer=$3; work=$4; shift 4
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
"$prog" "$@" > out.txt 2> err.txt
rc=$?
if [ $rc -ne 0 ]; then echo "FAIL: $prog exited with $rc"; cat err.txt; exit 1; fi
cat out.txt
"$python" "$here/compare_answer.py" "$answer" out.txt
