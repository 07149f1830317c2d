#!/usr/bin/env bash
# The seed experiment end to end (seed/passing-ship-paper.txt, docs/passing-ship.md), from the
# repository root with the program scripts/build.sh built:
#
#   bash scripts/seed-experiment.sh                 # steps 1-4
#   bash scripts/seed-experiment.sh --convergence   # and step 5, the seed's Figure 8
#   bash scripts/seed-experiment.sh --tables-5hz    # step 1 on the 26,000-panel mesh resolved to
#                                                   # 5 Hz (wake-headings-5hz.toml; hours of CPU)
#
# Runtimes on this 2-core machine (13 Dec 2026): step 1, the 6748-panel tables, 26 min wall and
# about 23 min of CPU under a load of 4-7 (an hour or more under a load of 15); steps 2-4 with the
# tables made, load 4-7: wake 6 s, synthesize 29 s, replay, spectra and diagnose 3 min (diagnose
# alone 8-10 min when two builds share the cores); step 5: 45 min 45 s wall and 608 s of CPU under
# a load of 15-20.
#
# 1. tables over the wake's headings  hydrobem solve cases/esso-osaka/wake-headings.toml
#                                     (6748 panels, or wake-headings-5hz.toml with --tables-5hz:
#                                     both write results/esso_osaka_wake.*; skipped when
#                                     results/esso_osaka_wake.1 is newer than the run file and
#                                     results/esso_osaka_wake.from names it, or is absent for
#                                     wake-headings.toml)
# 2. the Aurora's wake and suction    hydrobem wake cases/esso-osaka/passing-ship.toml
# 3. the seed-like experiment         hydrobem synthesize cases/esso-osaka/seed-synthesis.toml
#                                     T01-T10, gauge S1, six motions, 25 Hz, the directional truth
# 4. the seed's analysis of that folder, into cases/esso-osaka/results/seed-analysis/:
#      replay/    S1 and roll/pitch, measured against the long-crested replay at 240/250/260 deg
#                 (Figures 5-7), misfit.csv per run, heading and band (0-1.5, 1.5-5 Hz); in the
#                 frequency domain, the stepper's exact linear counterpart (no viscous damping here)
#      rao/       amplitude spectra of S1, roll, pitch of T01-T10 in 0-1.5 and 1.5-5 Hz
#                 (Figures 9-11); RAOs from the 10 largest DFT values and the pooled H1 against the
#                 computed RAOs at 240-260 deg (Figures 12-13)
#      diagnosis.json, diagnosis/   hydrobem diagnose, when the program has it
# 5. Figure 8 (--convergence)          hydrobem convergence cases/esso-osaka/convergence.toml
#      the roll RAO (and every other table) at 1000, 2000, 4000 and 6748 panels, ten frequencies
#      0.5-3 Hz (across the roll and pitch resonances, 0.8 and 0.95 Hz, and in the wake's band),
#      headings 250 deg (the paper's crest at 20 deg) and 190-260 deg; into
#      cases/esso-osaka/results/: esso_osaka_convergence.csv and .svg (|xi4| at 250 deg is Figure 8)
#      and figure8_roll_rao.csv (f in Hz, |roll RAO| in deg/m at 250 deg, a column per mesh).
# Environment: HYDROBEM = the program (default build/apps/hydrobem).
set -euo pipefail
cd "$(dirname "$0")/.."
hydrobem=${HYDROBEM:-build/apps/hydrobem}
case_dir=cases/esso-osaka
results=$case_dir/results
analysis=$results/seed-analysis
convergence=false
tables_run=$case_dir/wake-headings.toml
for arg in "$@"; do
  case $arg in
    --convergence) convergence=true ;;
    --tables-5hz) tables_run=$case_dir/wake-headings-5hz.toml ;;
    *) echo "usage: $0 [--convergence] [--tables-5hz]" >&2; exit 2 ;;
  esac
done
[[ -x $hydrobem ]] || { echo "error: $hydrobem not found: run scripts/build.sh first" >&2; exit 1; }
step() { echo "== $(date +%T) $*"; }

# The tables are the chosen run file's when they are newer than it and were made from it (tables
# without a .from file were made from wake-headings.toml).
made_from=$(cat $results/esso_osaka_wake.from 2> /dev/null || echo $case_dir/wake-headings.toml)
if [[ $results/esso_osaka_wake.1 -nt $tables_run && $made_from == "$tables_run" ]]; then
  step "1/5 tables at 180-270 deg: $results/esso_osaka_wake.* (from $tables_run) are up to date"
else
  step "1/5 tables at 180-270 deg (hydrobem solve $tables_run)"
  # --resume: a run stopped part way (a session's end, Ctrl-C) goes on from its checkpoint when the
  # script is run again (README, "Commands"); without one it solves the whole run.
  "$hydrobem" solve $tables_run --quiet --resume
  echo "$tables_run" > $results/esso_osaka_wake.from
fi

step "2/5 the Aurora's wake and suction (hydrobem wake $case_dir/passing-ship.toml)"
"$hydrobem" wake $case_dir/passing-ship.toml --quiet

step "3/5 the seed-like experiment T01-T10 (hydrobem synthesize $case_dir/seed-synthesis.toml)"
"$hydrobem" synthesize $case_dir/seed-synthesis.toml --quiet

step "4/5 the seed's analysis: replay at 240/250/260 deg, spectra, RAOs from records"
mkdir -p $analysis
"$hydrobem" replay $results/seed-experiment --method frequency --heading 250 --heading-spread 10 --band-edges 0,1.5,5 \
  -o $analysis/replay --json > $analysis/replay.json
"$hydrobem" rao-from-records $results/seed-experiment --heading 250 --heading-range 10 \
  -o $analysis/rao --json > $analysis/rao.json
if "$hydrobem" diagnose --help > /dev/null 2>&1; then
  "$hydrobem" diagnose $results/seed-experiment --json $analysis/diagnosis.json --report $analysis/diagnosis --quiet
  echo "diagnosis: $(grep -o '"cause": *"[a-z_]*"' $analysis/diagnosis.json | head -1)"
fi

if $convergence; then
  step "5/5 Figure 8: roll RAO against panel count (hydrobem convergence $case_dir/convergence.toml)"
  "$hydrobem" convergence $case_dir/convergence.toml --panels 1000,2000,4000,6748 --quiet
  # The roll rows at 250 deg of the study's table, in the seed's units (Hz, deg/m).
  awk -F, 'NR == 1 { printf "f_hz"; for (i = 5; i <= NF && $i ~ /^panels_/; ++i) { printf ",roll_deg_per_m_%s", substr($i, 8); last = i }; print ""; next }
           $1 == "rao_abs" && $2 == 4 && $4 == 250 { printf "%.4f", $3 / (2 * 3.141592653589793)
             for (i = 5; i <= last; ++i) printf ",%.6g", $i * 180 / 3.141592653589793; print "" }' \
    $results/esso_osaka_convergence.csv > $results/figure8_roll_rao.csv
  echo "Figure 8: $results/esso_osaka_convergence.svg, $results/figure8_roll_rao.csv"
else
  step "5/5 Figure 8 skipped (--convergence runs it)"
fi

# The finding: the long-crested replay against the directional truth, mean over T01-T10.
echo "replay from S1 against the directional truth (mean of T01-T10):"
awk -F, '!/^#/ && $1 != "run" && ($3 == "roll" || $3 == "pitch") {
           key = $3 " at " $4 " deg"; n[key]++; e[key] += $5; a[key] += $7 }
         END { for (k in n) printf "  %-18s NRMSE %6.2f   simulated/measured amplitude %6.2f\n", k, e[k] / n[k], a[k] / n[k] }' \
  $analysis/replay/misfit.csv | sort
echo "wrote $analysis/"
