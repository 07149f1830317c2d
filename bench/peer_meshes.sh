#!/usr/bin/env bash
# The six hemisphere meshes of ../shared/data/peer-meshes/ run as the peers ran them (its
# README): 10 frequencies omega 0.5 ... 5 rad/s, headings 0, 45, 90 deg, 6 modes, deep water,
# 2 threads, WAMIT output only, A(0)/A(inf) off (and a mass below the centre, so that the RAOs
# exist); first with lid = false (the peers' runs, no irregular-frequency removal), then with
# lid = true. Whole-process wall seconds, best of REPEATS (default 3), with that run's CPU seconds
# (user + system: the comparable figure on a loaded machine) and the load average before each
# mesh beside it, and the ratios against the first series of the peers' figures (Capytaine 2.3.1
# and HAMS). Goal (issue 19): Capytaine / hydrobem >= 3 and HAMS / hydrobem >= 5 with the lid
# off; >= 2.5 and >= 4 with the lid on.
#
# Usage, from the repository root (after a Release build in build/):
#   bash bench/peer_meshes.sh [HYDROBEM] [MESH_DIR]
# with HYDROBEM defaulting to build/apps/hydrobem and MESH_DIR to ../shared/data/peer-meshes
# (falling back to /work/shared/data/peer-meshes). REPEATS=1 for a quick look; PASSES="off" or
# "on" for one pass only; MESHES="hemi968 hemi2048_half" for some of the meshes.
set -euo pipefail

hydrobem=$(realpath "${1:-build/apps/hydrobem}")
mesh_dir=${2:-../shared/data/peer-meshes}
[[ -d $mesh_dir ]] || mesh_dir=/work/shared/data/peer-meshes
mesh_dir=$(realpath "$mesh_dir")
repeats=${REPEATS:-3}
passes=${PASSES:-"off on"}
[[ -x $hydrobem ]] || { echo "peer_meshes.sh: $hydrobem is not an executable" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The peers' wall seconds, first series of the data folder's README: Capytaine 2.3.1, HAMS.
declare -A capytaine=([hemi968]=3.30 [hemi968_half]=2.28 [hemi2048]=11.35 [hemi2048_half]=6.74
                      [hemi3872]=50.98 [hemi3872_half]=22.81)
declare -A hams=([hemi968]=3.56 [hemi968_half]=2.29 [hemi2048]=19.65 [hemi2048_half]=11.52
                 [hemi3872]=80.34 [hemi3872_half]=42.15)
read -r -a meshes <<<"${MESHES:-hemi968 hemi968_half hemi2048 hemi2048_half hemi3872 hemi3872_half}"

write_run_file() {  # mesh lid -> run file path
  local file="$work/$1_lid_$2.toml"
  cat >"$file" <<EOF
title = "peer mesh $1, lid $2"
[mesh]
file = "$mesh_dir/$1.gdf"
[frequencies]
unit = "rad/s"
start = 0.5
stop = 5.0
count = 10
[headings]
values = [0.0, 45.0, 90.0]
[mass]
cog = [0.0, 0.0, -0.2]
gyration_radii = [0.5, 0.5, 0.5]
[solver]
lid = $2
limits = false
[output]
folder = "$work/out_$1_$2"
prefix = "$1"
formats = ["wamit"]
EOF
  echo "$file"
}

timed_run() {  # run file -> "wall_seconds cpu_seconds" of one whole process (cpu: user + system)
  OMP_NUM_THREADS=2 OPENBLAS_NUM_THREADS=2 /usr/bin/time -f '%e %U %S' -o "$work/time" \
    "$hydrobem" solve "$1" --quiet >/dev/null
  read -r wall user system <"$work/time"
  echo "$wall $(echo "$user + $system" | bc -l)"
}

echo "hydrobem: $hydrobem ($(git -C "$(dirname "$0")" rev-parse --short HEAD 2>/dev/null || echo '?'))"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
echo "date: $(date -u '+%Y-%m-%d %H:%M UTC'), best of $repeats"
for lid in $passes; do
  lid_value=$([[ $lid == on ]] && echo true || echo false)
  if [[ $lid == on ]]; then goal_c=2.5; goal_h=4; else goal_c=3; goal_h=5; fi
  echo
  echo "lid $lid (goal: Capytaine / hydrobem >= $goal_c, HAMS / hydrobem >= $goal_h)"
  echo "| mesh | hydrobem (s) | its CPU (s) | load before | Capytaine 2.3.1 (s) | Capytaine / hydrobem | HAMS (s) | HAMS / hydrobem | goal |"
  echo "|---|---|---|---|---|---|---|---|---|"
  for mesh in "${meshes[@]}"; do
    run=$(write_run_file "$mesh" "$lid_value")
    load=$(cut -d' ' -f1 /proc/loadavg)
    best=
    for ((i = 0; i < repeats; ++i)); do
      read -r t cpu < <(timed_run "$run")
      if [[ -z $best ]] || (( $(echo "$t < $best" | bc -l) )); then best=$t; best_cpu=$cpu; fi
    done
    rc=$(echo "${capytaine[$mesh]} / $best" | bc -l)
    rh=$(echo "${hams[$mesh]} / $best" | bc -l)
    met=$(echo "$rc >= $goal_c && $rh >= $goal_h" | bc -l)
    printf '| %s | %.2f | %.2f | %s | %.2f | %.2f | %.2f | %.2f | %s |\n' "$mesh" "$best" "$best_cpu" "$load" \
      "${capytaine[$mesh]}" "$rc" "${hams[$mesh]}" "$rh" "$([[ $met == 1 ]] && echo met || echo NOT met)"
  done
done
