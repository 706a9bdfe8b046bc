#!/usr/bin/python3
"""Checks the Eulerian fiber fields written at write times (run.sh):
  - times: the fields are in exactly the solver's write times (the time
    directories with the cloud, less the seeded start time), with the
    classes volSymmTensorField and volScalarField; none anywhere in off/;
    in flow/ they carry the cloud name (fiberA.fibers, ...) and the write
    times hold nothing else than pimpleFoam's own output and the cloud;
  - equal to fiberPostProcess's from the same written cloud (<case>.pp);
  - analytic (aligned/): A = p p in every cell holding a segment, tr A = 1,
    A = 0 and alpha = 0 in the other cells; for every case and time
    sum_c alpha_c V_c = sum_s (pi/4) d_s^2 l_s over the written segments;
  - foamToVTK read the fields as volSymmTensorField/volScalarField.

Tolerances (eps = 2^-52):
  - fiberFoam against fiberPostProcess at writePrecision 17 (aligned,
    flow): 17 significant digits round-trip a double exactly, the cell of
    each segment is written as an integer and the particles are read back in
    the order they were written, so fiberPostProcess repeats the cloud's
    floating-point operations on the same doubles in the same order: the
    fields are bitwise equal, tolerance 0;
  - the same at writePrecision P = 10 (general): the cloud's directions,
    lengths and diameters carry a relative rounding e = 0.5 10^(1-P) =
    5e-10 each, and each written field value one more. A_ij is a weighted
    mean of p_i p_j (|p_i p_j| <= 1): e from each p factor, 2e from the
    weights (numerator and denominator), e from writing each of the two
    results: |dA| <= 6e. alpha = sum (pi/4) d^2 l / V: 2e from d^2, e from l,
    e from writing each: |d alpha| <= 5e alpha_max (V is the same mesh);
  - A = p p (aligned): all directions p_s within delta = max_s |p_s - p|
    of p = (1 2 2)/3 (delta measured on the written cloud, which the fields
    were computed from); A_c is a weighted mean of p_s p_s, each within
    2 delta + delta^2 of p p, plus (n + 2) eps for the n-term sums and the
    division: tol = 2 delta + delta^2 + (n + 2) eps. tr A = sum l |p_s|^2 /
    sum l: tol = max_s ||p_s|^2 - 1| + 3 e + (3 n + 4) eps (p_s as
    written, e from writing the three diagonal entries). delta itself must stay
    below 1e-12 (the fibers stay aligned in a uniform flow: the rates
    carry only the solve's round-off, a few hundred eps over ten steps);
  - sum alpha V against the fiber volume: each alpha_c is a sum of k_c
    volumes ((k_c - 1) eps) divided by V_c (eps), times V_c here (eps), the
    sum over the occupied cells adds (n_occ - 1) eps, the reference sum
    (n_seg - 1) eps; at P digits, e from writing alpha and 3e from the
    written d and l of the reference: tol = ((n_seg + n_occ + 4) eps + 4e)
    V_fiber (e = 0.5 10^(1-P) bounds a P-digit rounding, 5e-17 at P = 17,
    where the round trip is in fact exact).
"""
import glob
import math
import os
import re
import sys

import numpy as np

run = sys.argv[1]
eps = np.finfo(float).eps
failures = []
summary = []


def fail(msg):
    failures.append(msg)


def readVolField(path):
    """(class, internalField as an (nCells, nComp) array) of an ASCII volField"""
    text = open(path).read()
    cls = re.search(r"\bclass\s+(\S+);", text).group(1)
    m = re.search(r"internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\(", text)
    if m:
        nComp = {"scalar": 1, "vector": 3, "symmTensor": 6}[m.group(1)]
        n = int(m.group(2))
        body = text[m.end():]
        vals = [float(s) for s in re.sub(r"[()]", " ", body.split(";")[0]).split()]
        if len(vals) != n * nComp:
            fail(f"{path}: {len(vals)} values, expected {n * nComp}")
        return cls, np.array(vals[:n * nComp]).reshape(n, nComp)
    m = re.search(r"internalField\s+uniform\s+\(?([^;]*?)\)?\s*;", text)
    if not m:
        raise ValueError(f"{path}: no internalField")
    return cls, np.array([float(s) for s in m.group(1).split()]).reshape(1, -1)


def readCellVolumes(path):
    text = open(path).read()
    m = re.search(r"(?:value|internalField)\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(", text)
    n = int(m.group(1))
    return np.array([float(s) for s in text[m.end():].split(")")[0].split()[:n]])


def readIOField(path):
    """An ASCII IOField<label|scalar|vector> as an (n, nComp) array"""
    text = open(path).read()
    body = text[text.index("}", text.index("FoamFile")) + 1:]
    m = re.search(r"(\d+)\s*([({])", body)
    n = int(m.group(1))
    if m.group(2) == "{":
        inner = body[m.end():body.index("}", m.end())]
        vals = [float(v) for v in re.sub(r"[()]", " ", inner).split()]
        return np.tile(vals, (n, 1))
    inner = body[m.end():body.rindex(")")]
    a = np.array([float(v) for v in re.sub(r"[()]", " ", inner).split()])
    return a.reshape(n, -1)


def positionsCells(path):
    """Cell labels from a cloud's 'positions' file, in cloud order"""
    text = open(path).read()
    return np.array([int(m) for m in re.findall(r"\)\s+(\d+)\s*$", text, re.M)])


def full(a, nCells):
    return np.tile(a, (nCells, 1)) if a.shape[0] == 1 else a


def times(case, cloud):
    out = []
    for d in os.listdir(case):
        try:
            t = float(d)
        except ValueError:
            continue
        if os.path.isdir(f"{case}/{d}/lagrangian/{cloud}"):
            out.append((t, d))
    return [d for _, d in sorted(out)]


def checkCase(name, cloud, suffix, precision, aligned=None):
    case = f"{run}/{name}"
    Aname, alphaName = "fiberA" + suffix, "fiberVolumeFraction" + suffix
    V = readCellVolumes(f"{case}/0/V")
    nCells = len(V)
    cloudTimes = times(case, cloud)
    writeTimes = [t for t in cloudTimes if float(t) > 0]
    withFields = sorted({os.path.basename(os.path.dirname(p))
                         for p in glob.glob(f"{case}/*/fiberA*") + glob.glob(f"{case}/*/fiberVolumeFraction*")},
                        key=float)
    if withFields != writeTimes:
        fail(f"{name}: fields in times {withFields}, the write times are {writeTimes}")
    if len(writeTimes) < 2:
        fail(f"{name}: fewer than two write times ({writeTimes})")
    for t in writeTimes:
        for f in (Aname, alphaName):
            if not os.path.isfile(f"{case}/{t}/{f}"):
                fail(f"{name}: no {t}/{f}")
    e = 0.5 * 10.0 ** (1 - precision)
    for t in writeTimes:
        try:
            clsA, A = readVolField(f"{case}/{t}/{Aname}")
            clsV, alpha = readVolField(f"{case}/{t}/{alphaName}")
            _, Ap = readVolField(f"{case}.pp/{t}/{Aname}")
            _, alphap = readVolField(f"{case}.pp/{t}/{alphaName}")
        except (OSError, ValueError, AttributeError) as err:
            fail(f"{name} t={t}: {err}")
            continue
        if clsA != "volSymmTensorField" or clsV != "volScalarField":
            fail(f"{name} t={t}: classes {clsA}, {clsV}")
        A, alpha = full(A, nCells), full(alpha, nCells)[:, 0]
        Ap, alphap = full(Ap, nCells), full(alphap, nCells)[:, 0]
        if precision >= 17:
            tolA, tolAlpha = 0.0, 0.0
        else:
            tolA, tolAlpha = 6 * e, 5 * e * float(alpha.max())
        errA = float(np.max(np.abs(A - Ap)))
        errAlpha = float(np.max(np.abs(alpha - alphap)))
        if not (errA <= tolA and errAlpha <= tolAlpha):
            fail(f"{name} t={t}: fiberFoam vs fiberPostProcess: A {errA:.3g} (tol {tolA:.3g}),"
                 f" alpha {errAlpha:.3g} (tol {tolAlpha:.3g})")

        # The written cloud the fields were computed from
        cd = f"{case}/{t}/lagrangian/{cloud}"
        cells = positionsCells(f"{cd}/positions")
        p = readIOField(f"{cd}/direction")
        l = readIOField(f"{cd}/length")[:, 0]
        d = readIOField(f"{cd}/diameter")[:, 0]
        if len(cells) != len(l):
            fail(f"{name} t={t}: {len(cells)} cells in positions, {len(l)} segments")
            continue
        occupied = np.zeros(nCells, bool)
        occupied[cells] = True
        nSeg = np.bincount(cells, minlength=nCells)
        if np.any(A[~occupied] != 0) or np.any(alpha[~occupied] != 0):
            fail(f"{name} t={t}: non-zero fields in cells without a segment")
        if np.any(alpha[occupied] <= 0):
            fail(f"{name} t={t}: zero volume fraction in a cell holding a segment")
        # tr A = 1 where occupied
        n2 = np.abs(np.sum(p * p, axis=1) - 1)
        trA = A[:, 0] + A[:, 3] + A[:, 5]
        tolTr = float(n2.max()) + 3 * e + (3 * nSeg[occupied].max() + 4) * eps
        errTr = float(np.max(np.abs(trA[occupied] - 1)))
        if not errTr <= tolTr:
            fail(f"{name} t={t}: tr A - 1 = {errTr:.3g} > {tolTr:.3g}")
        # sum alpha V = fiber volume
        vFiber = float(np.sum(0.25 * math.pi * d * d * l))
        integral = float(np.sum(alpha * V))
        tolV = ((len(l) + int(occupied.sum()) + 4) * eps + 4 * e) * vFiber
        if not abs(integral - vFiber) <= tolV:
            fail(f"{name} t={t}: sum alpha V = {integral:.17g}, fiber volume {vFiber:.17g}"
                 f" (tol {tolV:.3g})")
        line = (f"{name} t={t}: {len(l)} segments in {int(occupied.sum())} cells; vs fiberPostProcess"
                f" |dA| {errA:.2g}, |dalpha| {errAlpha:.2g}; |trA-1| {errTr:.2g};"
                f" sum(alpha V)/V_fiber - 1 = {integral / vFiber - 1:.2g}")
        if aligned is not None:
            delta = float(np.max(np.linalg.norm(p - aligned, axis=1)))
            if not delta < 1e-12:
                fail(f"{name} t={t}: the fibers did not stay aligned: |p_s - p| up to {delta:.3g}")
            pp = np.outer(aligned, aligned)[[0, 0, 0, 1, 1, 2], [0, 1, 2, 1, 2, 2]]
            tolPP = 2 * delta + delta ** 2 + (nSeg.max() + 2) * eps
            errPP = float(np.max(np.abs(A[occupied] - pp)))
            if not errPP <= tolPP:
                fail(f"{name} t={t}: A - p p = {errPP:.3g} > {tolPP:.3g}")
            line += f"; delta {delta:.2g}, |A - pp| {errPP:.2g} (tol {tolPP:.2g})"
        summary.append(line)
    return writeTimes


checkCase("aligned", "fiberCloud", "", 17, aligned=np.array([1.0, 2.0, 2.0]) / 3)
checkCase("general", "fiberCloud", "", 10)
flowTimes = checkCase("flow", "fibers", ".fibers", 17)

# flow: the fiber fields only, nothing else added to the flow case
for t in flowTimes:
    entries = set(os.listdir(f"{run}/flow/{t}"))
    extra = entries - {"U", "p", "phi", "uniform", "lagrangian"}
    if extra != {"fiberA.fibers", "fiberVolumeFraction.fibers"}:
        fail(f"flow t={t}: entries {sorted(entries)}: expected pimpleFoam's U p phi uniform, the"
             " cloud and fiberA.fibers fiberVolumeFraction.fibers")

# off: no field files anywhere
found = glob.glob(f"{run}/off/*/fiberA*") + glob.glob(f"{run}/off/*/fiberVolumeFraction*")
if found:
    fail(f"off: field files written without eulerianFields: {found}")
if len(times(f"{run}/off", "fiberCloud")) < 3:
    fail("off: fiberFoam did not write its times")

# foamToVTK read both fields with their classes
log = open(f"{run}/aligned/log.foamToVTK").read()
for cls, f in (("volSymTensor", "fiberA"), ("volScalar", "fiberVolumeFraction")):
    if not re.search(rf"{cls}\w*\s*:.*\b{f}\b", log):
        fail(f"foamToVTK: no {cls} {f} in log.foamToVTK")
vtk = glob.glob(f"{run}/aligned/VTK/*/internal.vtu")
vtkText = "".join(open(v, errors="ignore").read() for v in vtk)
for f, n in (("fiberA", " NumberOfComponents='6'"), ("fiberVolumeFraction", "")):
    if not re.search(rf"Name='{f}'{n} format", vtkText):
        fail(f"foamToVTK: no array {f}{n} in {vtk}")

for s in summary:
    print(s)
if failures:
    for f in failures:
        print("FAIL:", f)
    sys.exit(1)
print("eulerianFields check: all passed")
