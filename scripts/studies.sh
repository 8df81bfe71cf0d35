#!/usr/bin/env bash
# Regenerate every figure of the paper's studies (docs/studies.md) from scratch: the cases and tables
# under build/studies/, the PNG figures docs/figures/studies_*.png, the verdict table and the magnitude table
# (examples/studies/magnitudes.py) of docs/studies.md.
# Usage: scripts/studies.sh [--quick] [--keep] [--jobs N] [--mpi N]
#   --quick   coarse grid and short runs (a smoke run): output and figures under build/studies-quick/,
#             docs/ untouched, verdicts printed to build/studies-quick/verdicts.md
#   --keep    keep the cases already finished (resume) instead of starting from scratch
#   --jobs N  parallel runs (default: the number of cores)
#   --mpi N   run the cases first with `mpirun -np N build/apps/sweep/vtgear-sweep` (rank 0 hands out, N-1
#             workers; docs/scaling.md) into the same case folders; the study scripts then find them done and
#             only tabulate and draw
# Installs what is missing (scripts/deps.sh python3-matplotlib), builds build/, and runs the three studies
# with Debian's /usr/bin/python3 (matplotlib, numpy). Seeds are fixed in the grid files; each study writes its
# parameter set (params.json, params.txt) into its output folder. The cases of all the studies run first in one
# pool (examples/studies/sweep.py --pool: no core idles between studies) through the Python package (vtgear.run,
# --jobs threads); VTGEAR=path runs them with that vtgear program instead, one process per case.
set -euo pipefail
cd "$(dirname "$0")/.."
quick="" keep=0 jobs=$(nproc) mpi=0
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick="--quick" ;;
    --keep) keep=1 ;;
    --jobs) jobs="$2"; shift ;;
    --mpi) mpi="$2"; shift ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) echo "scripts/studies.sh: unknown option '$1' (see --help)" >&2; exit 1 ;;
  esac
  shift
done
./scripts/deps.sh python3-matplotlib
./scripts/build.sh build
py=/usr/bin/python3
"$py" -c "import matplotlib, numpy" || { echo "scripts/studies.sh: $py lacks matplotlib/numpy" >&2; exit 1; }
prog=${VTGEAR:-$PWD/build/apps/vtgear} # only for the version record; VTGEAR, when set, also selects the runner
if [ -n "$quick" ]; then out=build/studies-quick; fig=$out/figures; else out=build/studies; fig=docs/figures; fi
[ "$keep" -eq 1 ] || rm -rf "$out"
mkdir -p "$out" "$fig"
"$prog" version > "$out/vtgear-version.txt" 2>&1 || true
status=0
start=$SECONDS
mpirun_args=(-np "$mpi")
[ "$mpi" -gt "$(nproc)" ] && mpirun_args+=(--oversubscribe)
[ "$(id -u)" -eq 0 ] && mpirun_args+=(--allow-run-as-root)
if [ "$mpi" -eq 0 ]; then # every study's cases (and the magnitude table's) in one pool: no core idles between studies
  "$py" examples/studies/sweep.py --pool $quick --out "$out" --jobs "$jobs" examples/studies/grids/rigid_flexible.json \
    examples/studies/grids/eccentricity.json examples/studies/grids/spectra.json examples/studies/grids/paper_300.json \
    || status=$?
  echo "cases of all studies (one pool): $((SECONDS - start)) s" | tee -a "$out/timing.txt"
fi
for s in rigid_flexible eccentricity spectra; do
  t0=$SECONDS
  if [ "$mpi" -gt 0 ]; then # the cases over MPI ranks; the folders are the study scripts' (the same names)
    OPENBLAS_NUM_THREADS=1 mpirun "${mpirun_args[@]}" build/apps/sweep/vtgear-sweep examples/studies/grids/$s.json \
      $quick --out "$out" --table "$out/$s-sweep.csv" || status=$?
  fi
  "$py" examples/studies/study_$s.py $quick --out "$out" --figures "$fig" --jobs "$jobs" || status=$?
  echo "study $s: $((SECONDS - t0)) s" | tee -a "$out/timing.txt"
done
# the magnitude table: the paper's numbers at 300 km/h beside ours (its 4 cases are cases of the studies above)
"$py" examples/studies/magnitudes.py --run $quick --out "$out" --jobs "$jobs" --print > "$out/magnitudes.md" || status=$?
if [ -n "$quick" ]; then
  "$py" examples/studies/trends.py --out "$out" > "$out/verdicts.md"
  echo "verdicts and magnitudes (quick run, not written into docs/): $out/verdicts.md, $out/magnitudes.md"
else
  "$py" examples/studies/trends.py --out "$out" --write docs/studies.md
  "$py" examples/studies/magnitudes.py $quick --out "$out" --write docs/studies.md
  echo "verdicts and the magnitude table written into docs/studies.md"
fi
if [ "$mpi" -gt 0 ]; then how="$mpi MPI ranks"; else how="$jobs processes"; fi
echo "all studies: $((SECONDS - start)) s on $how ($(nproc) cores)" | tee -a "$out/timing.txt"
[ "$status" -eq 0 ] || echo "scripts/studies.sh: some cases failed (status $status); see $out/*/failed.txt" >&2
exit "$status"
