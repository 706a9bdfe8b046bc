#!/usr/bin/python3
"""Checks a fiberPostProcess run (run.sh) against the CSV input and
analytic values:
  - VTK/fibers/fiberCloud_<i>.vtp: exactly one polyline per fiber, hinges =
    segments + fibers, hinge coordinates = the CSV rows; the .vtp.series
    lists the three times (also after the -latestTime rerun);
  - <time>/fiberA and <time>/fiberVolumeFraction: per cell, the
    length-weighted <pp> and the cylinder volume fraction of the segments
    whose centre lies in the cell; sum(alpha V) = fiber volume;
  - postProcessing/fiberStatistics/<time>/*.csv: A and A4 (segment and
    end-to-end), psi(phi), lengths and cumulative distributions;
  - the PNGs of fiberPlots exist, are not small and not one colour.

Tolerances (eps = 2^-52). Every number of the chain is written with 17
digits, which round-trips a double exactly, so only the arithmetic of
fiberSeed/fiberPostProcess and of this script differ:
  - span and length of a segment from CSV coordinates of magnitude up to
    X: each coordinate is rounded once (<= eps/2 X), the difference and the
    norm add eps each: relative error of l and of each p component
    d = (X/l_min + 2) eps;
  - A_ij = sum l p_i p_j / sum l: 2d from p_i p_j, d from the weights, two
    d-sized differences in numerator and denominator, (n + 2) eps from n
    summations and the division: tolA = 5d + (n + 2) eps; A4 (four
    factors of p): tolA4 = 7d + (n + 2) eps;
  - hinges: the cloud stores the centre c = (x_i + x_i+1)/2 in barycentric
    coordinates b of a tet of its cell and rebuilds it as x = sum_k b_k v_k
    (4 vertices of magnitude <= X): the b carry kappa eps (kappa <= 8 for
    the tets of a cube) and the sum 4 eps, then x_i = c - (l/2) p adds 3 eps:
    tolHinge = (4 + 3 kappa + 3 + 1) eps X = 32 eps X;
  - psi fractions (projected lengths, one sum, one division): 4d + (n + 2)
    eps; fiber lengths: d + 8 eps relative, cumulative fractions twice that
    plus N eps; sum(alpha V) against (pi/4) d^2 sum l: d from the lengths,
    (occupied cells + 4) eps from the divisions by V and the sums;
  - exact cases (all fibers along x): p = (dx, 0, 0)/sqrt(dx^2) = (+-1, 0, 0)
    exactly (IEEE sqrt of a square), so A and A4 are exact: tolerance 0.
"""
import csv
import glob
import json
import math
import os
import re
import sys
import xml.etree.ElementTree as ET

import matplotlib
matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import numpy as np  # noqa: E402

case = sys.argv[1]
eps = np.finfo(float).eps
failures = []
summary = []

# The fibersInBox mesh: 2 x 1 x 1 mm, 20 x 10 x 10 cells
nx, ny, nz, h = 20, 10, 10, 1e-4
X = 2e-3        # largest coordinate magnitude


def fail(msg):
    failures.append(msg)


def readHingeCsv(path):
    """fiberId -> list of hinges, in file order"""
    hinges = {}
    with open(path) as f:
        for row in csv.reader(line for line in f if not line.startswith("#")):
            if not row or row[0] == "fiberId":
                continue
            hinges.setdefault(int(row[0]), []).append([float(v) for v in row[1:4]])
    return {k: np.array(v) for k, v in hinges.items()}


def readStatsCsv(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def readField(path, nComp):
    """internalField of an ASCII OpenFOAM volField as an (nCells, nComp) array"""
    text = open(path).read()
    m = re.search(r"internalField\s+uniform\s+\(?([^;]*?)\)?\s*;", text)
    if m:
        v = np.array([float(s) for s in m.group(1).split()])
        return np.tile(v, (nx * ny * nz, 1))
    m = re.search(r"internalField\s+nonuniform\s+List<\w+>\s*(\d+)\s*\(", text)
    n = int(m.group(1))
    body = text[m.end():]
    values = np.array([float(s) for s in re.sub(r"[()]", " ", body.split(";")[0]).split()[:n * nComp]])
    return values.reshape(n, nComp)


def segmentsOf(hinges):
    """Segments in CSV order: fiberId, start, end, direction, length"""
    segs = []
    for fid, x in hinges.items():
        for i in range(len(x) - 1):
            span = x[i + 1] - x[i]
            l = math.sqrt(span @ span)
            segs.append((fid, x[i], x[i + 1], span / l, l))
    return segs


def cellOf(c):
    i, j, k = (int(math.floor(c[0] / h)), int(math.floor(c[1] / h)), int(math.floor(c[2] / h)))
    # a centre within 1e-3 h of a face could go either way: the test CSVs avoid that
    for v, q in zip(c, (i, j, k)):
        if abs(v / h - q) < 1e-3 or abs(v / h - q - 1) < 1e-3:
            fail(f"segment centre {c} lies on a cell face: fix the test CSV")
    return i + nx * (j + ny * k)


def positionsCells(path):
    """Cell labels from a cloud's legacy 'positions' file, in cloud order"""
    text = open(path).read()
    return [int(m) for m in re.findall(r"\)\s+(\d+)\s*$", text, re.M)]


def checkClose(what, got, want, tol):
    err = float(np.max(np.abs(np.asarray(got, float) - np.asarray(want, float))))
    if not err <= tol:
        fail(f"{what}: max error {err:.3g} > tolerance {tol:.3g}")
    return err


COMP6 = ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))
IDX4 = [(i, j, k, l) for i in range(3) for j in range(i, 3) for k in range(j, 3) for l in range(k, 3)]
AXES = "xyz"


def moments(ps, ws):
    ps = np.asarray(ps, float)
    ws = np.asarray(ws, float)
    W = ws.sum()
    A = np.einsum("n,ni,nj->ij", ws, ps, ps) / W
    A4 = np.einsum("n,ni,nj,nk,nl->ijkl", ws, ps, ps, ps, ps) / W
    return A, A4


def checkOrientationRow(label, row, A, A4, tolA, tolA4, count):
    if int(row["count"]) != count:
        fail(f"{label}: count {row['count']}, expected {count}")
    got = [float(row["A" + AXES[i] + AXES[j]]) for i, j in COMP6]
    eA = checkClose(f"{label} A", got, [A[i, j] for i, j in COMP6], tolA)
    got4 = [float(row["A4_" + "".join(AXES[q] for q in idx)]) for idx in IDX4]
    eA4 = checkClose(f"{label} A4", got4, [A4[idx] for idx in IDX4], tolA4)
    # checks of unit p: tr A = 1, A4_iijj = 1, A4_ijkk = A_ij
    checkClose(f"{label} trA", float(row["trA"]), 1.0, 3 * tolA)
    checkClose(f"{label} A4_iijj", float(row["A4_iijj"]), 1.0, 9 * tolA4)
    checkClose(f"{label} maxErrA4_ijkk", float(row["maxErrA4_ijkk"]), 0.0, 3 * tolA4 + tolA)
    return eA, eA4


sqrt2 = math.sqrt(2.0)
times = {
    "0": dict(csv="fibers.csv", d=2e-5, index=0),
    "1": dict(csv="aligned.csv", d=2e-5, index=1),
    "2": dict(csv="mix.csv", d=3e-5, index=2),
}

for tName, spec in times.items():
    hinges = readHingeCsv(f"{case}/constant/{spec['csv']}")
    segs = segmentsOf(hinges)
    nFib, nSeg = len(hinges), len(segs)
    lMin = min(s[4] for s in segs)
    delta = (X / lMin + 2) * eps
    exact = tName == "1"
    tolA = 0.0 if exact else 5 * delta + (nSeg + 2) * eps
    tolA4 = 0.0 if exact else 7 * delta + (nSeg + 2) * eps
    tolHinge = 32 * eps * X
    stats = f"{case}/postProcessing/fiberStatistics/{tName}"

    # ---- polylines ---------------------------------------------------------
    vtp = f"{case}/VTK/fibers/fiberCloud_{spec['index']}.vtp"
    if not os.path.isfile(vtp):
        fail(f"no {vtp}")
        continue
    piece = ET.parse(vtp).getroot().find("PolyData/Piece")
    nPoints, nLines = int(piece.get("NumberOfPoints")), int(piece.get("NumberOfLines"))
    if nLines != nFib:
        fail(f"{vtp}: {nLines} lines, expected one per fiber ({nFib})")
    if nPoints != nSeg + nFib:
        fail(f"{vtp}: {nPoints} points, expected segments + fibers = {nSeg + nFib}")
    arrays = {}
    for section in ("PointData", "CellData", "Points", "Lines"):
        for a in piece.find(section).iter("DataArray"):
            arrays[(section, a.get("Name"))] = np.array(a.text.split(), float)
    points = arrays[("Points", None)].reshape(-1, 3)
    offsets = arrays[("Lines", "offsets")].astype(int)
    conn = arrays[("Lines", "connectivity")].astype(int)
    cellIds = arrays[("CellData", "fiberId")].astype(int)
    if sorted(cellIds) != sorted(hinges) or len(offsets) != nFib or conn.size != nPoints:
        fail(f"{vtp}: fiberIds {list(cellIds)} / {len(offsets)} offsets / {conn.size}"
             f" connectivity entries do not match the CSV's {sorted(hinges)}")
        continue
    hingeErr = 0.0
    start = 0
    for line, fid in enumerate(cellIds):
        ids = conn[start:offsets[line]]
        start = offsets[line]
        want = hinges[fid]
        if len(ids) != len(want):
            fail(f"{vtp}: fiber {fid} has {len(ids)} hinges, the CSV {len(want)}")
            continue
        hingeErr = max(hingeErr, checkClose(f"{vtp} fiber {fid} hinges", points[ids], want, tolHinge))
        L = sum(np.linalg.norm(np.diff(want, axis=0), axis=1))
        checkClose(f"{vtp} fiber {fid} length", arrays[("CellData", "length")][line], L,
                   (delta + len(want) * eps) * L)
        if arrays[("CellData", "nSegments")][line] != len(want) - 1:
            fail(f"{vtp} fiber {fid}: nSegments {arrays[('CellData', 'nSegments')][line]}")
        if not np.all(arrays[("PointData", "fiberId")][ids] == fid):
            fail(f"{vtp} fiber {fid}: point data fiberId differs")

    # ---- orientation -------------------------------------------------------
    rows = {r["weighting"]: r for r in readStatsCsv(f"{stats}/orientation.csv")}
    if tName == "0":
        # general fibers: against the same formula evaluated here
        A, A4 = moments([s[3] for s in segs], [s[4] for s in segs])
        Ae, A4e = moments([(x[-1] - x[0]) / np.linalg.norm(x[-1] - x[0]) for x in hinges.values()],
                          [sum(np.linalg.norm(np.diff(x, axis=0), axis=1)) for x in hinges.values()])
    elif tName == "1":
        A = np.diag([1.0, 0, 0])
        A4 = np.zeros((3, 3, 3, 3))
        A4[0, 0, 0, 0] = 1.0
        Ae, A4e = A, A4
    else:
        # analytic, lengths in mm: x 0.2, y 0.2, z 0.1, diagonal 0.2 sqrt2,
        # L-shape 0.1 x + 0.1 y (end-to-end along the diagonal)
        ex, ey, ez, ed = np.eye(3)[0], np.eye(3)[1], np.eye(3)[2], np.array([1, 1, 0]) / sqrt2
        A, A4 = moments([ex, ey, ez, ed, ex, ey], [0.2, 0.2, 0.1, 0.2 * sqrt2, 0.1, 0.1])
        Ae, A4e = moments([ex, ey, ez, ed, ed], [0.2, 0.2, 0.1, 0.2 * sqrt2, 0.2])
        Ltot = 0.7 + 0.2 * sqrt2
        assert abs(A[0, 0] - (0.3 + 0.1 * sqrt2) / Ltot) < 1e-15 and abs(A[0, 1] - 0.1 * sqrt2 / Ltot) < 1e-15
    eA, eA4 = checkOrientationRow(f"t={tName} segmentLength", rows["segmentLength"], A, A4, tolA, tolA4, nSeg)
    eAe, _ = checkOrientationRow(f"t={tName} endToEnd", rows["endToEnd"], Ae, A4e, tolA, tolA4, nFib)

    # ---- psi(phi): 45 bins, plane normal z, phi from x ---------------------
    psi = readStatsCsv(f"{stats}/psi.csv")
    nBins = 45
    dphi = math.pi / nBins
    if len(psi) != nBins:
        fail(f"t={tName} psi.csv: {len(psi)} bins, expected {nBins}")
    want = np.zeros(nBins)
    for s in segs:
        p = s[3]
        lp = s[4] * math.hypot(p[0], p[1])
        if lp > 1e-12 * s[4]:
            phi = math.atan2(p[1], p[0])
            phi = phi - math.pi if phi >= math.pi / 2 else (phi + math.pi if phi < -math.pi / 2 else phi)
            want[min(int((phi + math.pi / 2) / dphi), nBins - 1)] += lp
    want /= want.sum()
    if tName == "1":
        analytic = np.zeros(nBins)
        analytic[22] = 1.0
    elif tName == "2":
        W = 0.6 + 0.2 * sqrt2
        analytic = np.zeros(nBins)
        analytic[22] = 0.3 / W      # x: fiber 0 and the L's first leg
        analytic[0] = 0.3 / W       # y (phi = -pi/2): fiber 1 and the L's second leg
        analytic[33] = 0.2 * sqrt2 / W
    else:
        analytic = want
    fraction = np.array([float(r["fraction"]) for r in psi])
    psiValues = np.array([float(r["psi"]) for r in psi])
    tolPsi = 0.0 if exact else 4 * delta + (nSeg + 2) * eps
    ePsi = checkClose(f"t={tName} psi fractions", fraction, analytic, tolPsi)
    checkClose(f"t={tName} psi fractions vs this script's binning", fraction, want, 4 * delta + (nSeg + 2) * eps)
    checkClose(f"t={tName} psi = fraction/dphi", psiValues * dphi, fraction, 4 * eps)
    checkClose(f"t={tName} integral psi dphi", psiValues.sum() * dphi, 1.0, (nBins + 4) * eps)
    lo = np.array([float(r["phiLow"]) for r in psi])
    checkClose(f"t={tName} psi bin edges", lo, -math.pi / 2 + dphi * np.arange(nBins), 4 * eps)

    # ---- lengths -----------------------------------------------------------
    lengths = readStatsCsv(f"{stats}/lengths.csv")
    Lf = {fid: sum(np.linalg.norm(np.diff(x, axis=0), axis=1)) for fid, x in hinges.items()}
    order = sorted(Lf, key=lambda k: Lf[k])
    gotL = np.array([float(r["length"]) for r in lengths])
    wantL = np.array([Lf[k] for k in order])
    if tName == "1":
        wantL = np.array([1e-4, 2e-4, 3e-4, 4e-4])     # analytic
        if [int(r["fiberId"]) for r in lengths] != [3, 5, 12, 7]:
            fail(f"t=1 lengths.csv fiber order {[r['fiberId'] for r in lengths]}, expected 3 5 12 7")
    tolL = (delta + 8 * eps) * wantL.max()
    eL = checkClose(f"t={tName} fiber lengths", gotL, wantL, tolL)
    checkClose(f"t={tName} cumNumber", [float(r["cumNumber"]) for r in lengths],
               np.arange(1, nFib + 1) / nFib, eps)
    checkClose(f"t={tName} cumLength", [float(r["cumLength"]) for r in lengths],
               np.cumsum(wantL) / wantL.sum(), 2 * (delta + (nFib + 8) * eps))
    if tName == "1":
        checkClose("t=1 cumLength analytic", [float(r["cumLength"]) for r in lengths],
                   [0.1, 0.3, 0.6, 1.0], 2 * (delta + (nFib + 8) * eps))

    # ---- fields --------------------------------------------------------------
    fA = readField(f"{case}/{tName}/fiberA", 6)
    alpha = readField(f"{case}/{tName}/fiberVolumeFraction", 1)[:, 0]
    V = readField(f"{case}/{tName}/V", 1)[:, 0]
    if tName == "0":
        # the tutorial's centres lie on cell faces: take OpenFOAM's cells
        cells = positionsCells(f"{case}/0/lagrangian/fiberCloud/positions")
    else:
        cells = [cellOf((s[1] + s[2]) / 2) for s in segs]
        cloudCells = positionsCells(f"{case}/{tName}/lagrangian/fiberCloud/positions")
        if cloudCells != cells:
            fail(f"t={tName}: the cloud's cells {cloudCells} differ from the geometric ones {cells}")
    sumLpp = np.zeros((len(V), 6))
    sumL = np.zeros(len(V))
    vol = np.zeros(len(V))
    for s, c in zip(segs, cells):
        sumLpp[c] += s[4] * np.array([s[3][i] * s[3][j] for i, j in COMP6])
        sumL[c] += s[4]
        vol[c] += math.pi / 4 * spec["d"] ** 2 * s[4]
    occupied = sumL > 0
    wantA = np.zeros_like(sumLpp)
    wantA[occupied] = sumLpp[occupied] / sumL[occupied, None]
    if tName == "1":
        wantA[occupied] = [1, 0, 0, 0, 0, 0]        # analytic, exact
    eField = checkClose(f"t={tName} fiberA cells", fA, wantA, tolA)
    if not np.all(fA[~occupied] == 0):
        fail(f"t={tName}: fiberA not zero in the cells without fibers")
    if tName == "2":
        c = cellOf(np.array([0.00055, 0.00025, 0.00025]))   # fiber 0's first segment + fiber 2
        checkClose("t=2 fiberA in the shared cell", fA[c], [0.5, 0, 0, 0, 0, 0.5], tolA)
    # volume fraction per cell: (pi/4) d^2 l / V with OpenFOAM's V
    checkClose(f"t={tName} fiberVolumeFraction cells", alpha * V, vol, (delta + 4 * eps) * vol.max())
    totalFiber = math.pi / 4 * spec["d"] ** 2 * sum(s[4] for s in segs)
    integral = float(np.sum(alpha * V))
    relVf = abs(integral - totalFiber) / totalFiber
    if relVf > delta + (occupied.sum() + 4) * eps:
        fail(f"t={tName}: sum(alpha V) = {integral:.17g}, fiber volume {totalFiber:.17g} (rel {relVf:.3g})")
    summ = {r["quantity"]: float(r["value"]) for r in readStatsCsv(f"{stats}/summary.csv")}
    checkClose(f"t={tName} summary meanVolumeFraction", summ["meanVolumeFraction"],
               totalFiber / V.sum(), (delta + (len(V) + occupied.sum() + 4) * eps) * totalFiber / V.sum())
    checkClose(f"t={tName} domain volume", V.sum(), 2e-9, len(V) * 4 * eps * 2e-9)
    if int(summ["nFibers"]) != nFib or int(summ["nSegments"]) != nSeg \
            or int(summ["occupiedCells"]) != occupied.sum():
        fail(f"t={tName} summary counts {summ['nFibers']} {summ['nSegments']} {summ['occupiedCells']}")
    checkClose(f"t={tName} summary meanFiberA",
               [summ["meanFiberA_" + AXES[i] + AXES[j]] for i, j in COMP6],
               [A[i, j] for i, j in COMP6], tolA + len(V) * eps)

    summary.append(f"t={tName}: {nFib} fibers {nSeg} segments; errors: hinges {hingeErr:.2g} m"
                   f" (tol {tolHinge:.2g}), A {eA:.2g} A4 {eA4:.2g} A_e2e {eAe:.2g} (tol {tolA:.2g}),"
                   f" psi {ePsi:.2g}, lengths {eL:.2g} m, fiberA cells {eField:.2g},"
                   f" sum(alpha V) rel {relVf:.2g}")

# ---- the series file ------------------------------------------------------------
try:
    series = json.load(open(f"{case}/VTK/fibers/fiberCloud.vtp.series"))
    entries = [(e["name"], float(e["time"])) for e in series["files"]]
    if entries != [("fiberCloud_0.vtp", 0.0), ("fiberCloud_1.vtp", 1.0), ("fiberCloud_2.vtp", 2.0)]:
        fail(f"fiberCloud.vtp.series lists {entries}")
except (OSError, ValueError, KeyError) as e:
    fail(f"fiberCloud.vtp.series: {e}")
if "fiberCloud_2.vtp" not in open(f"{case}/log.fiberPostProcess.latest").read():
    fail("fiberPostProcess -latestTime did not name its .vtp fiberCloud_2.vtp")

# ---- VTK's own reader, where ParaView's python modules are installed -----------
try:
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
except ImportError:
    summary.append("VTK reader: vtkmodules not installed (python3-paraview), XML parse only")
else:
    for vtp in sorted(glob.glob(f"{case}/VTK/fibers/*.vtp")):
        r = vtkXMLPolyDataReader()
        r.SetFileName(vtp)
        r.Update()
        pd = r.GetOutput()
        piece = ET.parse(vtp).getroot().find("PolyData/Piece")
        if r.GetErrorCode() or pd.GetNumberOfLines() != int(piece.get("NumberOfLines")) \
                or pd.GetNumberOfPoints() != int(piece.get("NumberOfPoints")) \
                or pd.GetCellData().GetArray("length") is None:
            fail(f"VTK reader: {vtp} reads as {pd.GetNumberOfLines()} lines, {pd.GetNumberOfPoints()} points")
    summary.append("VTK reader (vtkXMLPolyDataReader): line and point counts agree")

# ---- PNGs ---------------------------------------------------------------------------
for png in ("orientation.png", "psi_2.png", "lengths_2.png"):
    path = f"{case}/postProcessing/fiberStatistics/plots/{png}"
    if not os.path.isfile(path):
        fail(f"no {path}")
        continue
    size = os.path.getsize(path)
    img = mpimg.imread(path)[..., :3]
    # a single-colour image has variance 0; axes, text and data make more
    # than 1 % of the pixels differ from the white background
    var = float(img.var())
    nonWhite = float(np.mean(np.any(img < 0.99, axis=-1)))
    if size < 10_000 or var <= 1e-3 or nonWhite < 0.01:
        fail(f"{png}: {size} bytes, pixel variance {var:.3g}, {100 * nonWhite:.1f} % non-white")
    summary.append(f"{png}: {size} bytes, {img.shape[1]}x{img.shape[0]}, variance {var:.3g},"
                   f" {100 * nonWhite:.1f} % non-white")

for s in summary:
    print(s)
for f in failures:
    print("FAIL:", f)
print("fiberPostProcess check:", "OK" if not failures else f"FAILED ({len(failures)})")
sys.exit(1 if failures else 0)
