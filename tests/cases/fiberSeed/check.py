#!/usr/bin/python3
"""Checks the clouds that fiberSeed wrote for the dictionaries
system/fiberSeedDict.<name> of tests/cases/fiberSeed/case (results/<name>):
straight fibers of equal collinear segments, no two fibers closer than
a_i + a_j (an independent segment-distance routine), every fiber inside its
region, the count or volume-fraction target, the length distribution, the
orientation support, and the same cloud for the same seed.

Usage: check.py <run directory>"""
import math
import re
import sys

import numpy as np

case = sys.argv[1]
failures = []


def fail(msg):
    failures.append(msg)


# ---------------------------------------------------------------------------
# Reading the ascii cloud (writePrecision 15)

def foamList(path):
    """The list of an OpenFOAM ascii field file: N(...) or N{uniform}"""
    text = open(path).read()
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    text = re.sub(r"FoamFile\s*\{.*?\}", "", text, flags=re.S).strip()
    m = re.match(r"(\d+)\s*\{(.*)\}\s*$", text, flags=re.S)
    if m:
        n = int(m.group(1))
        value = [float(v) for v in m.group(2).replace("(", " ").replace(")", " ").split()]
        return np.tile(np.array(value), (n, 1)).squeeze(axis=1 if len(value) == 1 else None)
    m = re.match(r"(\d+)\s*\((.*)\)\s*$", text, flags=re.S)
    n = int(m.group(1))
    rows = [r for r in m.group(2).strip().split("\n") if r.strip()]
    if len(rows) != n:
        raise ValueError(f"{path}: {len(rows)} rows, header says {n}")
    return np.array([[float(v) for v in r.replace("(", " ").replace(")", " ").split()]
                     for r in rows]).squeeze()


class Cloud:
    """The segments and fibers of results/<name>"""

    def __init__(self, name):
        d = f"{case}/results/{name}"
        pos = foamList(f"{d}/positions")          # x y z celli
        self.c = pos[:, :3]
        self.p = foamList(f"{d}/direction").reshape(-1, 3)
        n = len(self.c)
        self.l = np.broadcast_to(foamList(f"{d}/length"), n).astype(float)
        self.d = np.broadcast_to(foamList(f"{d}/diameter"), n).astype(float)
        self.id = np.broadcast_to(foamList(f"{d}/fiberId"), n).astype(int)
        self.k = np.broadcast_to(foamList(f"{d}/segmentIndex"), n).astype(int)
        self.x0 = self.c - 0.5 * self.l[:, None] * self.p
        self.x1 = self.c + 0.5 * self.l[:, None] * self.p
        # Fibers: ends, length, diameter, direction
        self.fibers = {}
        for i in np.argsort(self.id * 100000 + self.k, kind="stable"):
            self.fibers.setdefault(self.id[i], []).append(i)
        self.nFibers = len(self.fibers)
        self.L = np.array([self.l[s].sum() for s in self.fibers.values()])
        self.D = np.array([self.d[s[0]] for s in self.fibers.values()])
        self.A = np.array([self.x0[s[0]] for s in self.fibers.values()])
        self.B = np.array([self.x1[s[-1]] for s in self.fibers.values()])
        self.P = np.array([self.p[s[0]] for s in self.fibers.values()])
        self.name = name

    def volume(self):
        return np.sum(math.pi * self.D**2 * self.L / 4 + math.pi * self.D**3 / 6)


# ---------------------------------------------------------------------------
# Segment-segment distance, independent of fiberCore::closestPoints: the
# minimum over the four end-point-to-segment distances and, where both
# parameters of the closest points of the infinite lines lie in [0, 1],
# the line-line distance. That minimum is the exact segment distance (the
# squared distance is convex on the unit square: its minimum is interior,
# or on an edge, i.e. an end point of one segment against the other).

def pointSegment(x, a, b):
    ab = b - a
    t = np.clip(np.einsum("ij,ij->i", x - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-300), 0, 1)
    return np.linalg.norm(x - (a + t[:, None] * ab), axis=1)


def segmentDistance(a0, a1, b0, b1):
    u = a1 - a0
    v = b1 - b0
    w = a0 - b0
    uu = np.einsum("ij,ij->i", u, u)
    vv = np.einsum("ij,ij->i", v, v)
    uv = np.einsum("ij,ij->i", u, v)
    uw = np.einsum("ij,ij->i", u, w)
    vw = np.einsum("ij,ij->i", v, w)
    det = uu * vv - uv * uv
    ok = det > 1e-12 * uu * vv
    s = np.where(ok, (uv * vw - vv * uw) / np.where(ok, det, 1), -1)
    t = np.where(ok, (uu * vw - uv * uw) / np.where(ok, det, 1), -1)
    interior = ok & (s >= 0) & (s <= 1) & (t >= 0) & (t <= 1)
    dLine = np.linalg.norm(w + s[:, None] * u - t[:, None] * v, axis=1)
    dist = np.minimum.reduce([pointSegment(a0, b0, b1), pointSegment(a1, b0, b1),
                              pointSegment(b0, a0, a1), pointSegment(b1, a0, a1)])
    return np.where(interior, np.minimum(dist, dLine), dist)


def checkSegmentDistance():
    """The routine against brute force on random segment pairs"""
    rng = np.random.default_rng(0)
    a0, a1, b0, b1 = (rng.normal(size=(200, 3)) for _ in range(4))
    b1[:20] = b0[:20] + (a1[:20] - a0[:20])     # parallel pairs
    s = np.linspace(0, 1, 801)
    worst = 0
    for i in range(len(a0)):
        pa = a0[i] + s[:, None] * (a1[i] - a0[i])
        pb = b0[i] + s[:, None] * (b1[i] - b0[i])
        brute = np.min(np.linalg.norm(pa[:, None, :] - pb[None, :, :], axis=2))
        exact = segmentDistance(a0[i:i + 1], a1[i:i + 1], b0[i:i + 1], b1[i:i + 1])[0]
        # brute force samples at spacing 1/800 of segments ~ 2 long: it is
        # above the exact distance by at most ~ (2/800) (first order at the
        # ends) and never below it
        worst = max(worst, brute - exact)
        if exact > brute + 1e-12 or brute - exact > 6e-3:
            fail(f"segment distance: pair {i} exact {exact} brute force {brute}")
    return worst


# Positions and directions carry 15 significant digits of ~1e-3 m, so the
# axis ends are known to ~1e-17 m; the lattice spacing exceeds d by
# 1e-9 d = 2e-14 m. A tolerance of 1e-14 m is far above the first and does
# not hide a real overlap (2a = 1e-5 to 2e-5 m).
TOL = 1e-14


def checkNoOverlap(cl):
    """min over segment pairs of different fibers of distance - (a_i + a_j)"""
    c, l, d = cl.c, cl.l, cl.d
    reach = 0.5 * l + 0.5 * d
    worst = np.inf
    for i in range(len(c) - 1):
        j = np.arange(i + 1, len(c))
        j = j[(cl.id[j] != cl.id[i])
              & (np.linalg.norm(c[j] - c[i], axis=1) < reach[i] + reach[j])]
        if len(j) == 0:
            continue
        dist = segmentDistance(np.repeat(cl.x0[i:i + 1], len(j), 0), np.repeat(cl.x1[i:i + 1], len(j), 0),
                               cl.x0[j], cl.x1[j])
        gap = dist - 0.5 * (d[i] + d[j])
        worst = min(worst, gap.min())
    if worst < -TOL:
        fail(f"{cl.name}: two fibers overlap: axis distance - (a_i + a_j) = {worst:g} m")
    return worst


def checkStraight(cl):
    """Each fiber: segments 0..N-1 of equal length, collinear, end to end"""
    for f, s in cl.fibers.items():
        if list(cl.k[s]) != list(range(len(s))):
            fail(f"{cl.name}: fiber {f} has segment indices {list(cl.k[s])}")
            return
        if np.ptp(cl.l[s]) > 1e-12 * cl.l[s[0]] or np.abs(cl.p[s] - cl.p[s[0]]).max() > 1e-12:
            fail(f"{cl.name}: fiber {f} is not straight with equal segments")
            return
        if len(s) > 1 and np.abs(cl.x1[s[:-1]] - cl.x0[s[1:]]).max() > TOL:
            fail(f"{cl.name}: fiber {f}: segments do not join")
            return


def insideBox(cl, lo, hi):
    lo, hi = np.array(lo), np.array(hi)
    a = 0.5 * cl.D[:, None]
    ok = np.all((cl.A >= lo + a - TOL) & (cl.A <= hi - a + TOL)
                & (cl.B >= lo + a - TOL) & (cl.B <= hi - a + TOL), axis=1)
    if not ok.all():
        fail(f"{cl.name}: {np.sum(~ok)} fibers stick out of the box {lo} {hi}")


def insideCylinder(cl):
    """Both axis ends at least a from the mantle and the end discs of the
    test's cylinder"""
    p1, p2, R = np.array([1e-4, 2.5e-4, 2.5e-4]), np.array([9e-4, 2.5e-4, 2.5e-4]), 2e-4
    ax = (p2 - p1) / np.linalg.norm(p2 - p1)
    H = np.linalg.norm(p2 - p1)
    a = 0.5 * cl.D
    for X in (cl.A, cl.B):
        h = (X - p1) @ ax
        r = np.linalg.norm((X - p1) - h[:, None] * ax, axis=1)
        if np.any(h < a - TOL) or np.any(h > H - a + TOL) or np.any(r > R - a + TOL):
            fail(f"{cl.name}: a fiber sticks out of the cylinder")


def phiTarget(cl, V, phi):
    """Reached phi and at most one fiber volume over it"""
    got = cl.volume() / V
    vMax = np.max(math.pi * cl.D**2 * cl.L / 4 + math.pi * cl.D**3 / 6)
    if not (phi <= got <= phi + vMax / V * (1 + 1e-12)):
        fail(f"{cl.name}: volume fraction {got} is not in [{phi}, {phi} + one fiber {vMax / V}]")
    return got


def logged(name):
    return open(f"{case}/log.fiberSeed.{name}").read()


# ---------------------------------------------------------------------------

bruteWorst = checkSegmentDistance()

# The mesh: [0, 1e-3] x [0, 5e-4] x [0, 5e-4]; cellZone right: x > 5e-4
mesh = ([0, 0, 0], [1e-3, 5e-4, 5e-4])

summary = []
for name in ("count", "countSeed2", "aligned", "planar", "lengths", "cylinder", "cellZone", "relax", "grow25",
             "growCylinder"):
    cl = Cloud(name)
    checkStraight(cl)
    gap = checkNoOverlap(cl)
    insideBox(cl, *mesh)
    m = re.search(r"^Placed (\d+) fibers, volume fraction (\S+)", logged(name), re.M)
    if not m or int(m.group(1)) != cl.nFibers:
        fail(f"{name}: the log does not report the {cl.nFibers} fibers placed")
    summary.append(f"{name}: {cl.nFibers} fibers, {len(cl.c)} segments, "
                   f"fraction {float(m.group(2)) if m else float('nan'):.4f}, min gap {gap:.3g} m")
    if name in ("count", "countSeed2"):
        if cl.nFibers != 200:
            fail(f"{name}: {cl.nFibers} fibers, not count 200")
        insideBox(cl, [5e-5] * 3, [9.5e-4, 4.5e-4, 4.5e-4])
        # segmentLength 5e-5: N = max(1, round(L/5e-5))
        for f, s in cl.fibers.items():
            if len(s) != max(1, round(cl.L[list(cl.fibers).index(f)] / 5e-5)):
                fail(f"{name}: fiber {f}: {len(s)} segments for L {cl.L[list(cl.fibers).index(f)]}")
                break
        if cl.L.min() < 1e-4 or cl.L.max() > 3e-4:
            fail(f"{name}: lengths outside uniform [1e-4, 3e-4)")
    elif name == "aligned":
        phi = phiTarget(cl, 1e-3 * 5e-4 * 5e-4, 0.3)
        if phi < 0.25 or np.abs(cl.P - [1, 0, 0]).max() > 0:
            fail(f"aligned: fraction {phi} < 0.25, or a fiber not along x")
        if any(len(s) != 4 for s in cl.fibers.values()):
            fail("aligned: nSegments 4 not kept")
    elif name == "planar":
        phi = phiTarget(cl, 1e-3 * 5e-4 * 2e-4, 0.27)
        insideBox(cl, [0, 0, 0], [1e-3, 5e-4, 2e-4])
        if phi < 0.25 or np.abs(cl.P[:, 2]).max() > 1e-12:
            fail(f"planar: fraction {phi} < 0.25, or a fiber out of the x-y plane")
    elif name == "lengths":
        # normal(1e-4, 2e-5) truncated at 0: mean shift sd phi(5)/Phi(5)
        # = 3e-11 m, negligible; the sample mean of n draws has the standard
        # error sd/sqrt(n): allow 4 of them (a false failure 6e-5 of runs)
        n = cl.nFibers
        err = abs(cl.L.mean() - 1e-4)
        if n != 1500 or err > 4 * 2e-5 / math.sqrt(n):
            fail(f"lengths: mean {cl.L.mean()} of {n} differs from 1e-4 by more than 4 sd/sqrt(n)")
        sd = cl.L.std(ddof=1)
        # the sample sd has standard error ~ sd/sqrt(2(n-1)) for a normal
        if abs(sd - 2e-5) > 4 * 2e-5 / math.sqrt(2 * (n - 1)):
            fail(f"lengths: sd {sd} differs from 2e-5 by more than 4 standard errors")
        if cl.D.min() < 4e-6 or cl.D.max() > 6e-6:
            fail("lengths: diameters outside uniform [4e-6, 6e-6)")
        summary[-1] += f", mean length {cl.L.mean():.6g} (4 se {4 * 2e-5 / math.sqrt(n):.2g}), sd {sd:.3g}"
    elif name == "cylinder":
        insideCylinder(cl)
        # histogram: bins -45, -15, 15, 45 (30 deg wide) have weight, so
        # |phi| < 60 deg from x in the x-y plane
        phi = np.degrees(np.arctan2(cl.P[:, 1], cl.P[:, 0]))
        phi = (phi + 90) % 180 - 90
        if np.abs(cl.P[:, 2]).max() > 1e-12 or np.abs(phi).max() > 60 + 1e-9:
            fail(f"cylinder: directions outside the histogram's bins (max |phi| {np.abs(phi).max()})")
        if cl.nFibers != 150:
            fail(f"cylinder: {cl.nFibers} fibers, not 150")
    elif name == "cellZone":
        phiTarget(cl, 5e-4 * 5e-4 * 5e-4, 0.1)
        if min(cl.A[:, 0].min(), cl.B[:, 0].min(), cl.c[:, 0].min()) < 5e-4:
            fail("cellZone: a fiber end or segment centre lies outside the zone x > 5e-4")
        if not set(np.round(cl.L, 12)) <= {1e-4, 2e-4, 3e-4}:
            fail(f"cellZone: lengths {sorted(set(cl.L))} not from the table")
    elif name == "relax":
        phiTarget(cl, 1e-3 * 5e-4 * 5e-4, 0.2)
    elif name == "grow25":
        # random 3-D, rp 20, 25 % in the cube [0, 4e-4]^3: the fraction from
        # the written cloud, every fiber inside the cube (no overlap: above)
        target = 0.25
        phi = phiTarget(cl, 4e-4**3, target)
        insideBox(cl, [0, 0, 0], [4e-4] * 3)
        if np.ptp(cl.L) > 0 or abs(cl.L[0] - 2e-4) > 1e-15 or abs(cl.D[0] - 1e-5) > 1e-18:
            fail(f"{name}: the fibers are not all L 2e-4, d 1e-5")
        # Isotropy. For N independent uniform directions, D = <pp> - I/3
        # has 5 independent components (orthonormal traceless basis), each
        # of variance (2/3)/5/N (|pp - I/3|^2 = 2/3 exactly), so
        # (15 N/2)|D|_F^2 is chi^2 with 5 degrees of freedom (CLT); its
        # 1 - 1e-4 quantile is 25.74. A traceless symmetric 3x3 has
        # max |eigenvalue| <= sqrt(2/3)|D|_F. Hence each eigenvalue is
        # within sqrt(2/3) sqrt(2 25.74/(15 N)) of 1/3 (0.048 for the 986
        # fibers here), and the order parameter S = (3 lambda_max - 1)/2
        # below 3/2 of that. The walls align fibers near them, but in a
        # cube the expected <pp> is invariant under the cube's symmetries,
        # whose only invariant symmetric tensor is a multiple of I: no
        # bias, only sampling (taken as that of independent fibers). The
        # packer's own effects (the RSA start's redrawn directions, the
        # rotations of the relaxation) are what this bounds: measured 0.021
        # to 0.031 from 1/3 over seeds 1, 3, 5, 7 (docs/fiberSeed.md). The
        # earlier start that redrew the direction on every trial came out
        # at the bound: 0.045 (seed 3, passes) and 0.049 (seed 5, fails).
        n = cl.nFibers
        lam = np.linalg.eigvalsh(cl.P.T @ cl.P / n)
        bound = math.sqrt(2 / 3) * math.sqrt(2 * 25.74 / (15 * n))
        S = 1.5 * lam.max() - 0.5
        if np.abs(lam - 1 / 3).max() > bound or S > 1.5 * bound:
            fail(f"{name}: <pp> eigenvalues {lam} (S {S:.3f}) not within {bound:.3f} of 1/3")
        summary[-1] += (f", <pp> eigenvalues {np.round(lam, 4)} (sampling bound 1/3 +- {bound:.3f}),"
                        f" S {S:.3f}, phi rp {phi * 20:.2f}")
        if phi < target:
            fail(f"{name}: fraction {phi} < {target}")
    elif name == "growCylinder":
        # the wall penalty on mantle and discs keeps every fiber inside
        insideCylinder(cl)
        phiTarget(cl, math.pi * 2e-4**2 * 8e-4, 0.2)
        if cl.L.min() < 1e-4 or cl.L.max() > 2e-4:
            fail("growCylinder: lengths outside uniform [1e-4, 2e-4)")

# Same seed: the same files; another seed: other positions
same = all(open(f"{case}/results/count/{f}").read() == open(f"{case}/results/countAgain/{f}").read()
           for f in ("positions", "direction", "length", "diameter", "fiberId", "segmentIndex"))
if not same:
    fail("the same seed gave a different cloud")
if open(f"{case}/results/count/positions").read() == open(f"{case}/results/countSeed2/positions").read():
    fail("seeds 1 and 2 gave the same positions")

for line in summary:
    print(line)
print(f"segment distance routine vs brute force: worst excess {bruteWorst:g}")
for f in failures:
    print("FAIL:", f)
print("fiberSeed clouds:", "OK" if not failures else "FAILED")
sys.exit(1 if failures else 0)
