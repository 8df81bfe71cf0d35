#!/usr/bin/env bash
# Mutation check: does the suite notice a 1 % error in a physics constant?
# Copies the working tree (tracked files, with uncommitted changes) to a scratch directory, builds it once,
# runs the suite unchanged (the baseline), then for each perturbation below applies a sed to the copy,
# rebuilds, reruns the suite and lists the tests that fail beyond the baseline's failures. A perturbation no
# test catches is reported as MISSED and the script exits 1. Not part of the suite (it rebuilds and reruns it
# once per perturbation); docs/validation.md "Mutation check" gives the last results.
#
# Usage: scripts/mutation_check.sh [-E regex] [-k] [-r dir] [names...]
#   -E regex  tests to leave out (passed to ctest -E), e.g. -E 'studies|install' for a quicker run
#   -k        keep the scratch directory (printed at the end)
#   -r dir    reuse a scratch directory kept by -k: the tree is copied over it and rebuilt incrementally
#   names     run only these perturbations (default: all)
# Environment: MUTATION_DIR (scratch parent, default ${TMPDIR:-/tmp}), JOBS (default 2).
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
exclude="" keep=0 reuse=""
while getopts "E:kr:" opt; do
  case $opt in
    E) exclude=$OPTARG ;;
    k) keep=1 ;;
    r) reuse=$OPTARG; keep=1 ;;
    *) sed -n '2,15p' "$0"; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
jobs=${JOBS:-2}

# name | file | pattern (sed basic regex, no '#': the sed delimiter) | replacement | what it perturbs (each by 1 %)
perturbations=(
  "mesh_stiffness|src/gear/gear_stiffness.c|if (k) \*k = 1.0 / c;|if (k) *k = 1.01 / c;|single-pair tooth stiffness k = 1/c (all mesh stiffness)"
  "hertz_constant|src/contact/hertz.c|pow(3.0 \* M_PI \* load \* ksum / 4.0, 2.0 / 3.0)|pow(3.03 * M_PI * load * ksum / 4.0, 2.0 / 3.0)|Hertz approach delta: the constant 3 pi/4 of (3 pi N k / 4)^(2/3)"
  "rail_iy|src/track/rail.c|7.745e-3, 3.217e-5,|7.745e-3, 3.24917e-5,|CHN60 vertical second moment of area 3.217e-5 m^4"
  "kalker_c22|src/contact/creep.c|{3.40, 3.67, 3.98}|{3.40, 3.7067, 3.98}|Kalker C22 at a/b = 1, nu = 0.25 (Table E.3)"
  "zhai_psi|src/solver/solver_params.c|VTG_REAL(\"solver.zhai_psi\", \"ratio\", 0.5,|VTG_REAL(\"solver.zhai_psi\", \"ratio\", 0.505,|Zhai integration parameter psi (default 0.5)"
  "zhai_contact_G|src/contact/contact_internal.h|VTG__ZHAI_CONICAL_A 4.57e-8|VTG__ZHAI_CONICAL_A 4.6157e-8|Zhai's contact constant G = 4.57e-8 R^-0.149 (conical tread; the one definition both vtg_hertz_zhai_constant and the wheel-rail element read)"
)

if [ -n "$reuse" ]; then
  scratch=$(cd "$reuse" && pwd)
  [ -f "$scratch/src/build/CMakeCache.txt" ] || { echo "$reuse: not a scratch directory of this script"; exit 2; }
else
  scratch=$(mktemp -d "${MUTATION_DIR:-${TMPDIR:-/tmp}}/vtgear-mutation.XXXXXX")
fi
cleanup() { if [ "$keep" = 0 ]; then rm -rf "$scratch"; else echo "scratch kept: $scratch"; fi; }
trap cleanup EXIT
src=$scratch/src
mkdir -p "$src"
# copy the tracked files; over a reused scratch only those that differ (cp gives them a new time, so the build
# recompiles exactly those, including a file a killed run left perturbed)
(cd "$repo" && git ls-files -z) | while IFS= read -r -d '' f; do
  [ -f "$repo/$f" ] || continue
  if ! cmp -s "$repo/$f" "$src/$f"; then mkdir -p "$(dirname "$src/$f")" && cp "$repo/$f" "$src/$f"; fi
done
if [ -z "$reuse" ]; then
  cmake -S "$src" -B "$src/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo > "$scratch/configure.log" 2>&1 ||
    { cat "$scratch/configure.log"; exit 1; }
fi

# run_suite LABEL: build, run ctest, print the failed test names (one per line) into $scratch/LABEL.failed
run_suite() {
  local label=$1
  if ! cmake --build "$src/build" -j "$jobs" > "$scratch/$label.build.log" 2>&1; then
    echo "BUILD FAILED" > "$scratch/$label.failed"
    return
  fi
  local args=(--test-dir "$src/build" -j "$jobs" --timeout 900)
  [ -n "$exclude" ] && args+=(-E "$exclude")
  ctest "${args[@]}" > "$scratch/$label.ctest.log" 2>&1 || true
  sed -n 's/^[[:space:]]*[0-9]* - \([^ ]*\) (\(Failed\|Timeout\|SEGFAULT\|Subprocess aborted\|Exception\).*/\1/p' \
    "$scratch/$label.ctest.log" | sort -u > "$scratch/$label.failed"
}

echo "baseline (unchanged copy of $repo)"
run_suite baseline
if grep -q "BUILD FAILED" "$scratch/baseline.failed"; then tail -20 "$scratch/baseline.build.log"; exit 1; fi
echo "  failing without any perturbation: $(tr '\n' ' ' < "$scratch/baseline.failed")"
missed=0
for entry in "${perturbations[@]}"; do
  IFS='|' read -r name file pat rep what <<< "$entry"
  if [ $# -gt 0 ] && [[ " $* " != *" $name "* ]]; then continue; fi
  cp "$src/$file" "$scratch/orig"
  sed -i "s#${pat}#${rep}#" "$src/$file"
  if cmp -s "$src/$file" "$scratch/orig"; then
    echo "$name: the pattern no longer matches $file (update this script)"
    missed=1
    continue
  fi
  run_suite "$name"
  cp "$scratch/orig" "$src/$file"
  caught=$(comm -23 "$scratch/$name.failed" "$scratch/baseline.failed" | tr '\n' ' ')
  if [ -n "$caught" ]; then
    echo "$name ($what): caught by $caught"
  else
    echo "$name ($what): MISSED"
    missed=1
  fi
done
# restore the build of the unchanged tree
cmake --build "$src/build" -j "$jobs" > /dev/null 2>&1 || true
exit $missed
