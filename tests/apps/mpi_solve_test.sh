#!/usr/bin/env bash
# `mpirun -n 2 hydrobem solve` against one process (a CTest test of HYDROBEM_MPI builds): every
# output file the same, byte for byte (cmp), for a run file (limits, RAOs, every format), for a
# WAMIT input set (mean drift: the potentials travel to rank 0) and for an iterative run (GMRES,
# each frequency started from the one before in its warm-start chain: the same chains on 1 and 2
# ranks); the same summary on stdout; a bad input stops both ranks with a non-zero exit and its
# message, once; --resume and another subcommand than solve are refused under mpirun, each reason
# shown once.
# Usage: mpi_solve_test.sh HYDROBEM MPIEXEC TEST_DATA
set -euo pipefail
hydrobem=$1 mpiexec=$2 data=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export SOURCE_DATE_EPOCH=1700000000  # the dates in the .out and the .nc (core/output_time.hpp)
# One thread per rank: the two ranks take the two cores of a small CI machine. Under the
# sanitizers (scripts/sanitize.sh), no leak check in the ranks: Open MPI keeps what MPI_Init
# allocates, in plugins LeakSanitizer cannot name for a suppression; the one-process runs keep it.
two_ranks() {
  OMP_NUM_THREADS=1 ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
    "$mpiexec" --allow-run-as-root --oversubscribe -n 2 "$hydrobem" "$@"
}

# Runs `solve INPUT` in one process and on two ranks, then compares what they wrote and printed.
compare() {
  local name=$1 input=$2
  "$hydrobem" solve "$input" -o "$work/$name/one" --quiet >"$work/$name.one.txt"
  two_ranks solve "$input" -o "$work/$name/two" --quiet >"$work/$name.two.txt"
  (cd "$work/$name/one" && ls) >"$work/$name.one.files"
  (cd "$work/$name/two" && ls) >"$work/$name.two.files"
  if ! diff "$work/$name.one.files" "$work/$name.two.files"; then
    echo "FAIL $name: two ranks wrote other files than one process"
    exit 1
  fi
  local count=0
  while read -r file; do
    cmp "$work/$name/one/$file" "$work/$name/two/$file" || { echo "FAIL $name: $file differs"; exit 1; }
    count=$((count + 1))
  done <"$work/$name.one.files"
  [ "$count" -ge 8 ] || { echo "FAIL $name: only $count files written"; exit 1; }
  # The summaries differ only in the output folder and the wall time.
  if ! diff <(sed -e 's|/one||; /wall time/d' "$work/$name.one.txt") \
            <(sed -e 's|/two||; /wall time/d' "$work/$name.two.txt"); then
    echo "FAIL $name: the summaries differ"
    exit 1
  fi
  echo "ok $name: $count files the same byte for byte"
}

compare run_file "$data/runs/hemisphere_small.toml"
cp "$data"/runs/sphere_two_frequencies.{pot,cfg,frc} "$data/runs/sphere.gdf" "$work/"
compare wamit_input "$work/sphere_two_frequencies.pot"
compare iterative "$data/runs/hemisphere_iterative.toml"
grep -q '"method": "iterative"' <("$hydrobem" solve "$data/runs/hemisphere_iterative.toml" \
    -o "$work/iterative/json" --quiet --json) || { echo "FAIL iterative: not solved by GMRES"; exit 1; }

# An input error on both ranks: a non-zero exit, the message shown once (by rank 0).
if two_ranks solve "$work/missing.toml" >"$work/bad.out" 2>"$work/bad.err"; then
  echo "FAIL: a missing run file exited with 0"
  exit 1
fi
shown=$(grep -c "hydrobem: error: .*missing.toml" "$work/bad.err" || true)
[ "$shown" -eq 1 ] || { echo "FAIL: the error was shown $shown times"; cat "$work/bad.err"; exit 1; }
echo "ok: a bad input stops both ranks, its message shown once"

# --resume under mpirun: refused (a checkpoint is one process's), the reason shown once, nothing written.
if two_ranks solve "$data/runs/hemisphere_small.toml" -o "$work/resume" --quiet --resume \
    >"$work/resume.out" 2>"$work/resume.err"; then
  echo "FAIL: --resume under mpirun exited with 0"
  exit 1
fi
shown=$(grep -c "hydrobem: error: --resume: a checkpoint is kept by one process only" "$work/resume.err" || true)
[ "$shown" -eq 1 ] || { echo "FAIL: the --resume refusal was shown $shown times"; cat "$work/resume.err"; exit 1; }
[ ! -e "$work/resume" ] || { echo "FAIL: a refused --resume wrote $work/resume"; exit 1; }
echo "ok: --resume is refused under mpirun, its reason shown once"

# Another subcommand under mpirun: refused (each rank would run all of it), the reason shown once.
if two_ranks hydrostatics "$work/sphere.gdf" >"$work/other.out" 2>"$work/other.err"; then
  echo "FAIL: hydrostatics under mpirun exited with 0"
  exit 1
fi
shown=$(grep -c "hydrobem: error: .hydrobem hydrostatics. runs in one process" "$work/other.err" || true)
[ "$shown" -eq 1 ] || { echo "FAIL: the refusal was shown $shown times"; cat "$work/other.err"; exit 1; }
echo "ok: another subcommand than solve is refused under mpirun, its reason shown once"
