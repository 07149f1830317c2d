"""Reads a WAMIT .out file the way WEC-Sim's BEMIO does (source/functions/BEMIO/readWAMIT.m and
the sort in normalizeBEM.m), re-implemented line for line from that source so that a test can
check that hydrobem's .out (rao/wamit_out_writer.hpp) gives BEMIO the same hydro struct as
WAMIT's own .out. Prints one JSON object; arrays are nested lists, 0-based where BEMIO is 1-based.

What is reproduced (BEMIO's behaviour, quirks included):
  * the file is read as its non-blank lines (textscan '%[^\\n\\r]' drops empty lines) and every
    test is a substring search (strfind);
  * numbers are read as textscan(line, '%f') does: the leading numbers of the text, up to the
    first token that is not one;
  * body names from the "Input from Geometric Data File" line (the token before ".gdf"), g,
    water depth (infinite -> inf), XBODY (BEMIO's `cg`), the median of the three volumes, the
    centre of buoyancy plus XBODY, the hydrostatic upper triangle mirrored as BEMIO mirrors it;
  * A and B from the 4th line after "Wave period (sec)" on, up to a line holding "*****",
    "EXCITING FORCES AND MOMENTS" or "RESPONSE AMPLITUDE OPERATORS"; Ainf from the
    "Wave period = zero" block (A(0) is read into a local variable by BEMIO and dropped);
  * excitation from the section selected by ex_coeff ("diffraction", "haskind" or "rao"), per
    "Wave Heading" block, re = |X| cos(phase), im = |X| sin(phase), up to BEMIO's stop lines;
  * mean drift md_mc (Momentum Conservation), md_pi (Pressure Integration), md_cs (Control
    Surface) as |F| cos(phase);
  * a row that is not numbers where BEMIO expects one (BEMIO would stop with an index error)
    is reported as an error.
Usage: python3 read_like_bemio_wamit.py FILE.out"""
import json
import math
import statistics
import sys

STARS = "*******************************"
MOMENTUM = "SURGE, SWAY & YAW DRIFT FORCES (Momentum Conservation)"
CONTROL = "SURGE, SWAY, HEAVE, ROLL, PITCH & YAW DRIFT FORCES (Control Surface)"
PRESSURE = "SURGE, SWAY, HEAVE, ROLL, PITCH & YAW DRIFT FORCES (Pressure Integration)"


class BemioWouldFail(Exception):
    pass


def numbers(text):
    """textscan(text, '%f'): the leading numbers of the text."""
    values = []
    for token in text.split():
        try:
            values.append(float(token))
        except ValueError:
            break
    return values


def after_colon(line):
    return line[line.index(":") + 1:] if ":" in line else ""


def row(line, count):
    values = numbers(line)
    if len(values) < count:
        raise BemioWouldFail("BEMIO would fail reading a row from: " + line.strip())
    return values


class Grow:
    """A MATLAB array that grows to the largest index assigned (unassigned entries are 0)."""

    def __init__(self):
        self.data = {}

    def set(self, index, value):
        self.data[index] = value

    def dense(self, shape):
        def build(prefix, dims):
            if not dims:
                return self.data.get(prefix, 0.0)
            return [build(prefix + (i,), dims[1:]) for i in range(dims[0])]
        return build((), list(shape))

    def extent(self, axis):
        return max((k[axis] + 1 for k in self.data), default=0)


def read(raw, ex_coeff):
    n_lines = len(raw)
    h = {"body": [], "Nf": 0, "Nb": 0, "cg": [], "Vo": [], "cb": [], "T": [], "w": []}
    khs = None
    khs_all = []
    a, b, ainf = Grow(), Grow(), Grow()
    ex_ma, ex_ph = Grow(), Grow()
    drift = {"md_mc": Grow(), "md_cs": Grow(), "md_pi": Grow()}
    theta = []
    for n in range(n_lines):
        line = raw[n]
        if (("Input from Geometric Data File" in line or "N=" in line) and
                (".GDF" in line or ".gdf" in line)):
            tokens = [t for t in line.replace(".", " ").split(" ") if t]
            h["body"].append(tokens[-2])
        if "Gravity:" in line:
            h["g"] = numbers(line.split()[1])[0]
        if "Water depth:" in line:
            token = line.split()[2]
            h["h"] = math.inf if token == "infinite" else float(token)
        if "XBODY =" in line:
            h["Nb"] += 1
            t = line.split()
            h["cg"].append([float(t[2]), float(t[5]), float(t[8])])
        if "Volumes (VOLX,VOLY,VOLZ):" in line:
            h["Vo"].append(statistics.median(numbers(after_colon(line))))
        if "Center of Buoyancy (Xb,Yb,Zb):" in line:
            cb = numbers(after_colon(line))
            h["cb"].append([h["cg"][-1][i] + cb[i] for i in range(3)])
        if "Hydrostatic and gravitational" in line:  # one per body (BEMIO's Khs(:, :, body))
            khs = [[0.0] * 6 for _ in range(6)]
            khs_all.append(khs)
            c3 = numbers(after_colon(raw[n + 1]))
            for j in range(3):
                khs[2][2 + j] = c3[j]
                khs[2 + j][2] = c3[j]
            c4 = numbers(after_colon(raw[n + 2]))
            for j in range(3):
                khs[3][3 + j] = c4[j]
            for j in range(2):
                khs[3 + j][3] = c4[j]
            c5 = numbers(after_colon(raw[n + 3]))
            for j in range(2):
                khs[4][4 + j] = c5[j]
        if "Wave period" in line:
            kind = None
            if "Wave period = infinite" in line:
                kind = "A0"
            if "Wave period = zero" in line:
                kind = "Ainf"
            if "Wave period (sec)" in line:
                kind = "AB"
                h["Nf"] += 1
                period = numbers(line[line.index("=") + 1:])[0]
                h["T"].append(period)
                h["w"].append(2 * math.pi / period)
            i = 4
            while (STARS not in raw[n + i] and "EXCITING FORCES AND MOMENTS" not in raw[n + i] and
                   "RESPONSE AMPLITUDE OPERATORS" not in raw[n + i]):
                if kind == "Ainf":
                    v = row(raw[n + i], 3)
                    ainf.set((int(v[0]) - 1, int(v[1]) - 1), v[2])
                elif kind == "AB":
                    v = row(raw[n + i], 4)
                    a.set((h["Nf"] - 1, int(v[0]) - 1, int(v[1]) - 1), v[2])
                    b.set((h["Nf"] - 1, int(v[0]) - 1, int(v[1]) - 1), v[3])
                elif kind == "A0":
                    row(raw[n + i], 3)
                i += 1
        if (("HASKIND EXCITING FORCES AND MOMENTS" in line and ex_coeff == "haskind") or
                ("DIFFRACTION EXCITING FORCES AND MOMENTS" in line and ex_coeff == "diffraction") or
                ("RESPONSE AMPLITUDE OPERATORS" in line and ex_coeff == "rao")):
            nh = 0
            i = n + 1
            theta = []
            while "Wave Heading" in raw[i]:
                nh += 1
                theta.append(numbers(after_colon(raw[i]))[0])
                i += 2
                while (STARS not in raw[i] and "EXCITING FORCES AND MOMENTS" not in raw[i] and
                       "RESPONSE AMPLITUDE OPERATORS" not in raw[i] and MOMENTUM not in raw[i] and
                       CONTROL not in raw[i] and "Wave Heading" not in raw[i]):
                    v = row(raw[i], 3)
                    index = (h["Nf"] - 1, nh - 1, abs(int(v[0])) - 1)
                    ex_ma.set(index, v[1])
                    ex_ph.set(index, math.radians(v[2]))
                    i += 1
                    if i >= n_lines:
                        break
                if i >= n_lines:
                    break
        for title, key, stops in ((MOMENTUM, "md_mc", (MOMENTUM, CONTROL, PRESSURE)),
                                  (CONTROL, "md_cs", (MOMENTUM, CONTROL, PRESSURE)),
                                  (PRESSURE, "md_pi", (MOMENTUM, CONTROL))):
            if title not in line:
                continue
            nh = 0
            i = n + 1
            while "Wave Heading" in raw[i]:
                nh += 1
                i += 2
                while (STARS not in raw[i] and "EXCITING FORCES AND MOMENTS" not in raw[i] and
                       "RESPONSE AMPLITUDE OPERATORS" not in raw[i] and
                       not any(s in raw[i] for s in stops) and "Wave Heading" not in raw[i]):
                    v = row(raw[i], 3)
                    magnitude, phase = v[1], math.radians(v[2])
                    if math.isnan(magnitude):
                        magnitude, phase = 0.0, 0.0
                    drift[key].set((h["Nf"] - 1, nh - 1, abs(int(v[0])) - 1),
                                   magnitude * math.cos(phase))
                    i += 1
                    if i >= n_lines:
                        break
                if i >= n_lines:
                    break
    nf, nh = h["Nf"], len(theta)
    # normalizeBEM: sort by ascending frequency when the file is not.
    order = sorted(range(nf), key=lambda k: h["w"][k])
    modes = max(6, ex_ma.extent(2) if ex_ma.data else 6)
    dofs = 6 * max(1, h["Nb"])  # BEMIO sizes A and B 6 Nb square (readWAMIT.m)

    def sort(table):
        return [table[k] for k in order]

    result = {
        "body": h["body"], "g": h.get("g"), "h": str(h.get("h")), "Nb": h["Nb"], "cg": h["cg"],
        "Vo": h["Vo"], "cb": h["cb"], "Khs": khs if len(khs_all) <= 1 else khs_all,
        "Nf": nf, "Nh": nh, "theta": theta,
        "T": [h["T"][k] for k in order], "w": [h["w"][k] for k in order],
        "A": sort(a.dense((nf, dofs, dofs))), "B": sort(b.dense((nf, dofs, dofs))),
        "Ainf": ainf.dense((dofs, dofs)) if ainf.data else None,
    }
    if ex_ma.data:
        ma = sort(ex_ma.dense((nf, nh, modes)))
        ph = sort(ex_ph.dense((nf, nh, modes)))
        result["ex_ma"] = ma
        result["ex_ph"] = ph
        result["ex_re"] = [[[m * math.cos(p) for m, p in zip(mr, pr)] for mr, pr in zip(mk, pk)]
                           for mk, pk in zip(ma, ph)]
        result["ex_im"] = [[[m * math.sin(p) for m, p in zip(mr, pr)] for mr, pr in zip(mk, pk)]
                           for mk, pk in zip(ma, ph)]
    for key, table in drift.items():
        if table.data:
            result[key] = sort(table.dense((nf, table.extent(1), 6)))
    return result


def main():
    with open(sys.argv[1]) as f:
        raw = [line.rstrip("\r\n") for line in f if line.strip()]
    out = {}
    for ex_coeff in ("diffraction", "haskind", "rao"):
        try:
            out[ex_coeff] = read(raw, ex_coeff)
        except BemioWouldFail as error:
            out[ex_coeff] = {"error": str(error)}
    print(json.dumps(out))


if __name__ == "__main__":
    main()
