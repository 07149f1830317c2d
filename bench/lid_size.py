#!/usr/bin/env python3
"""The generated lid's panel size against accuracy and speed (issue 19), on a hemisphere of
radius 1 (the peers' meshes of ../shared/data/peer-meshes/).

For each lid size factor F (lid panels of F x the median body panel size, `[solver]
lid_panel_size`; F = 0: no lid) it solves the mesh
  - at Hulme's K a rows in [0.1, 5] (heading 0): the RMS deviation of the normalised heave and
    surge A and B from Hulme's table (tests/data/analytic/hulme1982_hemisphere.csv; the two
    transcription suspects of tests/panel/hemisphere_hulme_test.cpp left out), the worst single
    deviation, and the largest change of any A or B against the finest lid (the first factor
    given, relative to that frequency's largest entry);
  - as bench/peer_meshes.sh runs it (10 frequencies 0.5-5 rad/s, 3 headings, 2 threads, no
    limits, WAMIT output): the best wall time of REPEATS (default 3).

Usage, from the repository root after a Release build:
    python3 bench/lid_size.py [--hydrobem build/apps/hydrobem] [--mesh PATH.gdf] [--factors 1,2,3,4,6,0]
"""
import argparse
import math
import os
import re
import subprocess
import tempfile
import time

G = 9.81
SUSPECTS = {("surge", 0.7, "A"), ("surge", 3.4, "B")}


def median_panel_size(gdf):
    """Median longest diagonal of the GDF's quadrilaterals (panel/boundary_surface.cpp's size)."""
    lines = open(gdf).read().split("\n")
    count = int(lines[3].split()[0])
    values = [float(x) for line in lines[4:] for x in line.split()]
    sizes = []
    for k in range(count):
        p = [values[12 * k + 3 * i: 12 * k + 3 * i + 3] for i in range(4)]
        sizes.append(max(math.dist(p[0], p[2]), math.dist(p[1], p[3])))
    return sorted(sizes)[count // 2]


def hulme_rows(path):
    rows = []
    for line in open(path):
        if line.startswith("#") or line.startswith("mode") or not line.strip():
            continue
        mode, ka, a, b = line.strip().split(",")[:4]
        if ka != "inf" and 0.1 - 1e-12 <= float(ka) <= 5 + 1e-12:
            rows.append((mode, float(ka), float(a), float(b)))
    return rows


def run_file(folder, mesh, omegas, headings, lid_line):
    path = os.path.join(folder, "run.toml")
    with open(path, "w") as out:
        out.write(f'''title = "lid size study"
[mesh]
file = "{mesh}"
[environment]
g = {G}
rho = 1000.0
[frequencies]
unit = "rad/s"
values = [{", ".join(repr(w) for w in omegas)}]
[headings]
values = [{", ".join(repr(h) for h in headings)}]
[mass]
cog = [0.0, 0.0, -0.2]
gyration_radii = [0.5, 0.5, 0.5]
[solver]
{lid_line}
limits = false
[output]
folder = "{folder}/out"
prefix = "h"
formats = ["wamit"]
''')
    return path


def solve(hydrobem, path):
    env = dict(os.environ, OMP_NUM_THREADS="2", OPENBLAS_NUM_THREADS="2")
    started = time.monotonic()
    subprocess.run([hydrobem, "solve", path, "--quiet"], check=True, env=env,
                   stdout=subprocess.DEVNULL)
    return time.monotonic() - started


def read_dot1(path):
    """{(K rounded, i, j): (A_bar, B_bar)} of a WAMIT .1 (ULEN = 1), positive periods only."""
    table = {}
    for line in open(path):
        p = line.split()
        if len(p) >= 5 and float(p[0]) > 0:
            omega = 2 * math.pi / float(p[0])
            table[(round(omega * omega / G, 4), int(p[1]), int(p[2]))] = (float(p[3]), float(p[4]))
    return table


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser.add_argument("--hydrobem", default=os.path.join(root, "build/apps/hydrobem"))
    parser.add_argument("--mesh", default=next(
        (p for p in (os.path.join(root, "../shared/data/peer-meshes/hemi968.gdf"),
                     "/work/shared/data/peer-meshes/hemi968.gdf") if os.path.exists(p)), None))
    parser.add_argument("--factors", default="1,2,3,4,6,0")
    args = parser.parse_args()
    factors = [float(f) for f in args.factors.split(",")]
    repeats = int(os.environ.get("REPEATS", "3"))
    median = median_panel_size(args.mesh)
    rows = hulme_rows(os.path.join(root, "tests/data/analytic/hulme1982_hemisphere.csv"))
    kas = sorted({r[1] for r in rows})
    print(f"mesh {args.mesh}: median body panel {median:.4f} m; {args.hydrobem}")
    print("| lid size factor | lid panels | Hulme RMS | worst vs Hulme "
          "| largest change vs the first factor's lid | wall, peers' run (s) |")
    print("|---|---|---|---|---|---|")
    reference = None
    with tempfile.TemporaryDirectory() as work:
        for factor in factors:
            folder = os.path.join(work, f"f{factor}")
            os.makedirs(folder)
            lid = "lid = false" if factor == 0 else f"lid = true\nlid_panel_size = {factor * median}"
            solve(args.hydrobem, run_file(folder, args.mesh, [math.sqrt(k * G) for k in kas], [0.0], lid))
            table = read_dot1(os.path.join(folder, "out/h.1"))
            out = open(os.path.join(folder, "out/h.out")).read()
            lid_panels = re.search(r"Free surface panels:\s*(\d+)", out)
            squares, worst = [], (0.0, "")
            for mode, ka, a, b in rows:
                k = 3 if mode == "heave" else 1
                got = [v / (2 * math.pi / 3) for v in table[(round(ka, 4), k, k)]]
                for q, ref, value in (("A", a, got[0]), ("B", b, got[1])):
                    if (mode, ka, q) in SUSPECTS:
                        continue
                    squares.append((value - ref) ** 2)
                    if abs(value - ref) > worst[0]:
                        worst = (abs(value - ref), f"{mode} {q} at Ka {ka}")
            if reference is None:
                reference, change = table, "-"
            else:
                largest = 0.0
                for ka in {key[0] for key in reference}:
                    keys = [key for key in reference if key[0] == ka]
                    scale = max(max(abs(x) for x in reference[key]) for key in keys)
                    for key in keys:
                        delta = max(abs(x - y) for x, y in zip(table[key], reference[key]))
                        largest = max(largest, delta / scale)
                change = f"{largest:.2e}"
            peers = os.path.join(folder, "peers")
            os.makedirs(peers)
            path = run_file(peers, args.mesh, [0.5 + 0.5 * i for i in range(10)], [0.0, 45.0, 90.0], lid)
            wall = min(solve(args.hydrobem, path) for _ in range(repeats))
            print(f"| {factor:g} | {lid_panels.group(1) if lid_panels else 0} | "
                  f"{math.sqrt(sum(squares) / len(squares)):.6f} | {worst[0]:.4f} ({worst[1]}) | "
                  f"{change} | {wall:.2f} |", flush=True)


if __name__ == "__main__":
    main()
