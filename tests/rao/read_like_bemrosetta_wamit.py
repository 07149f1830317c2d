"""Reads a WAMIT .out file the way BEMRosetta does (BEMRosetta_cl/wamit.cpp, Wamit::Load_out and
Wamit::Load_A), re-implemented from that source so that a test can check that hydrobem's .out
(rao/wamit_out_writer.hpp) gives BEMRosetta the same data as WAMIT's own .out. Unlike BEMIO,
BEMRosetta counts lines: after each title it skips a fixed number of lines and reads rows up to
the next blank line, and it takes numbers by their field position (whitespace-separated).
Prints one JSON object (0-based indices; complex values as [re, im]).

Reproduced: body name (file title on "Input from Geometric Data File:"), g and length scale,
depth (-1 for infinite) and density, XBODY, VOLX, centres of gravity and buoyancy, the mass
matrix built from the radii of gyration (rho VOLX as mass), the hydrostatic upper triangle, and
after "Output from": the headings (5-field heading lines; 6-field ones are drift headings), A(0)
("Wave period = infinite") and A(inf) ("Wave period = zero") 6 lines below their title, then per
"Wave period (sec)" the added mass and damping, the diffraction excitation, the RAOs and the
mean drift of the Momentum Conservation (.8) and Pressure Integration (.9) sections.
Usage: python3 read_like_bemrosetta_wamit.py FILE.out"""
import cmath
import json
import math
import os
import sys


class Lines:
    def __init__(self, lines):
        self.lines, self.pos = lines, 0

    def eof(self):
        return self.pos >= len(self.lines)

    def get(self, count=1):
        line = ""
        for _ in range(count):
            line = self.lines[self.pos] if not self.eof() else ""
            self.pos += 1
        return line


def field(line, i):
    return float(line.split()[i])


def rows_until_blank(lines):
    while not lines.eof():
        line = lines.get().strip()
        if not line:
            return
        yield line


def polar(magnitude, degrees):
    return cmath.rect(magnitude, math.radians(degrees))


def read(path):
    with open(path) as f:
        lines = Lines([line.rstrip("\r\n") for line in f])
    d = {"name": None, "rho": None, "C": None, "M": None}
    while not lines.eof():
        line = lines.get()
        if "N=" in line:
            raise ValueError("a line holds 'N=', BEMRosetta would read it as a body: " + line)
        if "Input from Geometric Data File:" in line:
            text = line.split("Input from Geometric Data File:")[1].strip()
            d["name"] = os.path.splitext(os.path.basename(text))[0]
        elif "Gravity:" in line:
            d["g"], d["len"] = field(line, 1), field(line, 4)
        elif "Water depth:" in line:
            token = line.split()[2]
            d["h"] = -1.0 if token.lower() == "infinite" else float(token)
            if "Water density:" in line:
                d["rho"] = field(line, 5)
        elif "Water density:" in line:
            d["rho"] = field(line, 2)
        elif "XBODY =" in line:
            d["c0"] = [field(line, 2), field(line, 5), field(line, 8)]
        elif "Volumes (VOLX,VOLY,VOLZ):" in line:
            d["Vo"] = float(line.split("Volumes (VOLX,VOLY,VOLZ):")[1].split()[0])
        elif "Center of Gravity  (Xg,Yg,Zg):" in line:
            d["cg"] = [field(line, i) for i in (4, 5, 6)]
        elif "Center of Buoyancy (Xb,Yb,Zb):" in line:
            d["cb"] = [field(line, i) for i in (4, 5, 6)]
        elif "Radii of gyration:" in line and d["rho"] is not None and "Vo" in d:
            r = [[field(line, i) for i in (3, 4, 5)]]
            for _ in range(2):
                below = lines.get()
                r.append([field(below, i) for i in (0, 1, 2)])
            mass = d["rho"] * d["Vo"]
            m = [[0.0] * 6 for _ in range(6)]
            for i in range(3):
                m[i][i] = 1.0
                for j in range(3):
                    m[3 + i][3 + j] = r[i][j] ** 2
            cx, cy, cz = d.get("cg", [0.0, 0.0, 0.0])
            m[1][5] = m[5][1] = cx
            m[2][4] = m[4][2] = -cx
            m[2][3] = m[3][2] = cy
            m[0][5] = m[5][0] = -cy
            m[0][4] = m[4][0] = cz
            m[1][3] = m[3][1] = -cz
            d["M"] = [[mass * v for v in row] for row in m]
        elif "Hydrostatic and gravitational" in line:
            c = [[0.0] * 6 for _ in range(6)]
            l3, l4, l5 = lines.get(), lines.get(), lines.get()
            c[2][2] = field(l3, 1)
            c[2][3] = c[3][2] = field(l3, 2)
            c[2][4] = c[4][2] = field(l3, 3)
            c[3][3] = field(l4, 1)
            c[3][4] = c[4][3] = field(l4, 2)
            c[3][5] = field(l4, 3)
            c[4][4] = field(l5, 1)
            c[4][5] = field(l5, 2)
            d["C"] = c
        elif "Output from" in line:
            read_results(lines, d)
            break
    return d


def read_results(lines, d):
    start = lines.pos
    head, mdhead, nf, found_nh = [], [], 0, False
    while not lines.eof():
        line = lines.get()
        if "Wave period (sec)" in line:
            nf += 1
            if head and not found_nh:
                found_nh = True
        elif not found_nh:
            if head and "*********************" in line:
                found_nh = True
            elif "Wave Heading (deg) :" in line:
                tokens = line.split()
                if len(tokens) == 5 and not any(abs(h - float(tokens[4])) < 0.001 for h in head):
                    head.append(float(tokens[4]))
                elif len(tokens) == 6 and (float(tokens[4]), float(tokens[5])) not in mdhead:
                    mdhead.append((float(tokens[4]), float(tokens[5])))
    nh = len(head)
    d.update({"Nf": nf, "Nh": nh, "head": head, "w": []})

    def limit(title):
        lines.pos = start
        while not lines.eof() and title not in lines.get():
            pass
        if lines.eof():
            return None
        a = [[None] * 6 for _ in range(6)]
        lines.get(6)
        for row in rows_until_blank(lines):
            t = row.split()
            a[int(t[0]) - 1][int(t[1]) - 1] = float(t[2])
        return a

    d["A0"] = limit("Wave period = infinite")
    d["Ainf"] = limit("Wave period = zero")
    lines.pos = start
    a = [[[None] * 6 for _ in range(6)] for _ in range(nf)]
    b = [[[None] * 6 for _ in range(6)] for _ in range(nf)]
    tables = {"ex": {}, "rao": {}, "md8": {}, "md9": {}}
    ifr = -1

    def headings(key, ifr, drift):
        ih = 0
        while not lines.eof():
            line = lines.get()
            if "Wave Heading (deg) :" not in line:
                continue
            t = line.split()
            if drift:
                iih = mdhead.index((float(t[4]), float(t[5])))
            else:
                iih = next(i for i, h in enumerate(head) if abs(h - float(t[4])) < 0.001)
            lines.get(3)
            for row in rows_until_blank(lines):
                r = row.split()
                value = polar(float(r[1]), float(r[2]))
                index = (ifr, iih if key != "ex" else ih, abs(int(r[0])) - 1)
                tables[key][index] = value.real if drift else [value.real, value.imag]
            ih += 1
            if ih >= nh:
                break

    while not lines.eof():
        line = lines.get()
        if "2nd-order" in line:
            break
        if "Wave period (sec)" not in line:
            continue
        ifr += 1
        t = line.split()
        d["w"].append(2 * math.pi / float(t[4] if t[3] == "=" else t[3]))
        while not lines.eof():
            line = lines.get()
            if "ADDED-MASS AND DAMPING COEFFICIENTS" in line:
                lines.get(2)
                for row in rows_until_blank(lines):
                    r = row.split()
                    a[ifr][int(r[0]) - 1][int(r[1]) - 1] = float(r[2])
                    b[ifr][int(r[0]) - 1][int(r[1]) - 1] = float(r[3])
            elif "DIFFRACTION EXCITING FORCES AND MOMENTS" in line:
                headings("ex", ifr, False)
            elif "RESPONSE AMPLITUDE OPERATORS" in line:
                headings("rao", ifr, False)
            elif "SURGE, SWAY & YAW DRIFT FORCES (Momentum Conservation)" in line:
                headings("md8", ifr, True)
            elif "SURGE, SWAY, HEAVE, ROLL, PITCH & YAW DRIFT FORCES (Pressure Integration)" in line:
                headings("md9", ifr, True)
            elif ("VELOCITY VECTOR IN FLUID DOMAIN" in line or
                  "HYDRODYNAMIC PRESSURE IN FLUID DOMAIN" in line or
                  "*************************************" in line):
                break
    d["A"], d["B"] = a, b
    for key, table in tables.items():
        count = len(mdhead) if key.startswith("md") else nh
        zero = 0.0 if key.startswith("md") else None
        d[key] = [[[table.get((k, h, i), zero) for i in range(6)] for h in range(count)]
                  for k in range(nf)] if table else None


if __name__ == "__main__":
    print(json.dumps(read(sys.argv[1])))
