#!/usr/bin/env bash
# One frequency of the seed's hull (the Esso Osaka generator, 0.82 m of water, lid on, y = 0
# symmetry, A(0)/A(inf) off, WAMIT output only) at several panel counts (issue 17): whole-process
# wall and CPU seconds, peak memory (max RSS), unknowns per symmetry class and GMRES steps, and
# the cost growth fitted as t = c N^p (least squares on log t against log N, wall and CPU) over
# the panel counts run. The solver method is `auto` unless METHOD says otherwise.
#
# Usage, from the repository root (after a Release build in build/):
#   bash bench/large_hull.sh [PANELS...]          (default 6748 12500 25000 50000)
# Environment: HZ (default 5.0, the seed's top frequency), HEADINGS (default "240.0, 250.0,
# 260.0", the seed's wake headings; a TOML list body), METHOD (auto | direct | iterative),
# EVEN=true for meshes/tanker_hull's even panels, THREADS (default 2).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
hydrobem=$root/build/apps/hydrobem
[[ -x $hydrobem ]] || { echo "large_hull.sh: $hydrobem is not an executable" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
panels=("$@")
((${#panels[@]})) || panels=(6748 12500 25000 50000)
hz=${HZ:-5.0}
headings=${HEADINGS:-"240.0, 250.0, 260.0"}
method=${METHOD:-auto}
even=${EVEN:-false}
threads=${THREADS:-2}

echo "hydrobem: $hydrobem ($(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo '?'))"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), $threads threads"
echo "date: $(date -u '+%Y-%m-%d %H:%M UTC'); $hz Hz, headings [$headings], method $method, even_panels $even"
echo
echo "| panels | unknowns per class | method | GMRES steps per class | wall (s) | CPU (s) | max RSS (MB) | load before |"
echo "|---|---|---|---|---|---|---|---|"
: >"$work/fit"
for n in "${panels[@]}"; do
  cat >"$work/run.toml" <<TOML
[mesh]
generator = "esso-osaka"
panels = $n
even_panels = $even
symmetry = true
[environment]
depth = 0.82
[frequencies]
unit = "Hz"
values = [$hz]
[headings]
values = [$headings]
[mass]
mass = 214.15
gyration_radii = [0.1705, 0.7947, 0.80]
[solver]
method = "$method"
lid = true
limits = false
[output]
folder = "out"
formats = ["wamit"]
TOML
  load=$(cut -d' ' -f1 /proc/loadavg)
  if ! OMP_NUM_THREADS=$threads /usr/bin/time -f '%e %U %S %M' -o "$work/time" \
      "$hydrobem" solve --quiet --json "$work/run.toml" >"$work/summary.json" 2>"$work/stderr"; then
    echo "| $n | failed: $(tail -1 "$work/stderr") | | | | | | $load |"
    continue
  fi
  read -r wall user system rss_kb <"$work/time"
  /usr/bin/python3 - "$work/summary.json" "$n" "$wall" "$user" "$system" "$rss_kb" "$load" \
      "$work/fit" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
n, wall, user, system, rss_kb, load, fit = sys.argv[2:]
cpu = float(user) + float(system)
f = s["solver"][0]
steps = ", ".join(str(i) for i in f["iterations"]) or "-"
print(f"| {n} | {s['unknowns_per_symmetry_class']} | {f['method']} | {steps} | {float(wall):.1f} "
      f"| {cpu:.1f} | {int(rss_kb) / 1024:.0f} | {load} |")
open(fit, "a").write(f"{n} {wall} {cpu}\n")
PY
done
/usr/bin/python3 - "$work/fit" <<'PY'
import math, sys
rows = [tuple(map(float, line.split())) for line in open(sys.argv[1]) if line.strip()]
if len(rows) < 2:
    sys.exit(0)
def fit(col):  # least squares of log t = log c + p log N
    xs = [math.log(r[0]) for r in rows]
    ys = [math.log(r[col]) for r in rows]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    p = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
    return p, math.exp(my - p * mx)
print()
for name, col in (("wall", 1), ("CPU", 2)):
    p, c = fit(col)
    print(f"fitted {name}: t = {c:.3g} s x N^{p:.2f} over N = {int(rows[0][0])}..{int(rows[-1][0])}")
PY
