#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz/ (clang, ASan + UBSan, in ./build-fuzz) and runs
# them one after the other, each for SECONDS (default 600), at the lowest CPU priority.
#
#   bash scripts/fuzz.sh [SECONDS] [HARNESS ...]     e.g. bash scripts/fuzz.sh 60 gdf wamit_1
#
# Harnesses (without the fuzz_ prefix): gdf stl obj ply pnl nemoh wamit_1 wamit_2 wamit_3 wamit_4
# wamit_hst wamit_mmx wamit_pot wamit_cfg wamit_frc fnames_wam run_file simulation_file
# experiment_toml experiment_csv synthesis_spec checkpoint (default: all of them).
#
# Per harness, under build-fuzz/fuzz/NAME/: corpus/ (seeded from tests/data, cases/ and
# tests/fuzz/seeds, grown by libFuzzer and kept between runs), findings/ (crash-*, timeout-*,
# leak-* inputs: each one a bug to fix and a regression test in tests/*/fuzz_regression_test.cpp),
# and fuzz.log. The last line per harness in build-fuzz/fuzz/summary.txt: executions, coverage
# (libFuzzer's cov = edges, ft = features) and the number of findings. Exit status 1 when any
# harness left a finding.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
seconds=${1:-600}
shift || true
all=(gdf stl obj ply pnl nemoh wamit_1 wamit_2 wamit_3 wamit_4 wamit_hst wamit_mmx wamit_pot
     wamit_cfg wamit_frc fnames_wam run_file simulation_file experiment_toml experiment_csv
     synthesis_spec checkpoint)
harnesses=("$@")
[[ ${#harnesses[@]} -gt 0 ]] || harnesses=("${all[@]}")

bash scripts/setup.sh fuzz
bash scripts/sanitize.sh --configure-only
nice -n 19 cmake --build build-fuzz -j "$(nproc)" --target "${harnesses[@]/#/fuzz_}"

data=tests/data
wamit=$data/wamit
hemisphere=$wamit/01_hemisphere_R1_deep_quarter
seeds=tests/fuzz/seeds
# The seed files of a harness (libFuzzer reads only their first -max_len bytes).
seeds_of() {
  case $1 in
    gdf) echo $data/runs/sphere.gdf $wamit/*/*.gdf $hemisphere/sphere.GDF ;;
    stl | obj | ply | pnl | nemoh) echo $seeds/$1/* ;;
    wamit_1) echo $wamit/*/*.1 tests/fuzz/fixtures/sphere.1 $data/tanker/tanker.1 ;;
    wamit_2 | wamit_3 | wamit_4) echo tests/fuzz/fixtures/sphere.3 ;;  # one layout, .1 fixture's periods
    wamit_hst) echo $wamit/*/*.hst $data/tanker/tanker.hst ;;
    wamit_mmx) echo $wamit/*/*.mmx ;;
    wamit_cfg) echo $wamit/*/*.cfg $wamit/*/config.wam $data/runs/*.cfg ;;
    wamit_pot | wamit_frc) echo $wamit/*/*.${1#wamit_} $data/runs/*.${1#wamit_} ;;
    fnames_wam) echo $wamit/*/fnames.wam ;;
    run_file) echo cases/esso-osaka/run.toml cases/esso-osaka/convergence.toml \
                   cases/esso-osaka/wake-headings.toml $data/runs/*.toml $data/tanker/tanker.toml ;;
    simulation_file) echo $data/timedomain/*.toml $seeds/simulation_file/* ;;
    experiment_toml) echo tests/fuzz/fixtures/experiment/experiment.toml ;;
    experiment_csv) echo tests/fuzz/fixtures/experiment/*/*.csv ;;
    synthesis_spec) echo $seeds/synthesis_spec/* cases/synthetic/*.toml cases/esso-osaka/seed-synthesis.toml ;;
    checkpoint) echo $seeds/checkpoint/* ;;
    *) echo "unknown harness $1" >&2; exit 2 ;;
  esac
}
# The pot and frc harnesses take a first byte choosing the layout (and the pot's second byte
# IPERIN); their seeds get that prefix: each file once per layout.
prefixes_of() {
  case $1 in
    wamit_pot) echo "\x00\x01 \x01\x01" ;;
    wamit_frc) echo "\x00 \x01" ;;
    *) echo "" ;;
  esac
}

out=build-fuzz/fuzz
mkdir -p "$out"
status=0
for name in "${harnesses[@]}"; do
  dir=$out/$name
  mkdir -p "$dir/corpus" "$dir/findings"
  for file in $(seeds_of "$name"); do
    base=$(basename "$file")
    prefixes=$(prefixes_of "$name")
    if [[ -z $prefixes ]]; then
      cp "$file" "$dir/corpus/seed-$base"
    else
      for p in $prefixes; do printf "$p" | cat - "$file" > "$dir/corpus/seed-${#p}-$(echo "$p" | tr -d '\\')-$base"; done
    fi
  done
  echo "fuzz_$name: ${seconds} s" >&2
  started=$SECONDS
  # -jobs=1 -workers=1: one process; its log is fuzz-0.log in the working directory.
  # The harnesses' scratch folders go to $dir/tmp, removed after the run (libFuzzer ends with
  # _Exit, so their own clean-up at exit does not run).
  mkdir -p "$dir/tmp"
  (cd "$dir" && TMPDIR=$root/$dir/tmp LSAN_OPTIONS=suppressions=$root/tests/fuzz/lsan.supp nice -n 19 "$root/build-fuzz/tests/fuzz/fuzz_$name" -jobs=1 -workers=1 \
     -max_total_time="$seconds" -max_len=32768 -timeout=60 -rss_limit_mb=4096 \
     -print_final_stats=1 -artifact_prefix=findings/ corpus > /dev/null 2>&1 || true)
  ran=$((SECONDS - started))  # less than asked when a finding stopped it
  rm -rf "$dir/tmp"
  mv "$dir/fuzz-0.log" "$dir/fuzz.log"
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$dir/fuzz.log" | grep -o '[0-9]*$' || echo '?')
  last=$(grep -E '^#[0-9]+' "$dir/fuzz.log" | tail -1)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<< "$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<< "$last")
  findings=$(find "$dir/findings" -type f | wc -l)
  line="$(date -u +%FT%TZ) $name seconds=$ran executions=$execs cov=$cov ft=$ft corpus=$(ls "$dir/corpus" | wc -l) findings=$findings"
  echo "$line" | tee -a "$out/summary.txt"
  [[ $findings -eq 0 ]] || status=1
done
exit $status
