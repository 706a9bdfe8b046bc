#!/usr/bin/python3
"""Post-processing of shear-cell runs (tutorials/shearCell, the case test
tests/cases/shearCell). Per case (named by its fraction):

  A.csv             strain, A_ij = <e e> (e: unit end-to-end vector)
  psi.csv           psi(phi), 10-degree bins over (-90, 90], averaged over
                    the window, for the fibers and for the exact Jeffery
                    orbits of the same initial orientations (same times)
  contacts.csv      strain, segment pairs in the cut-off, fiber pairs, wall
                    contacts (log)
  approach.csv      strain, the closest surface gap between two fibers and
                    between a fiber and a wall, over the radius a
  checks.csv        per written time: segments, total length, hinges
                    beyond the walls, parked segments
  summary.json      the width of psi and the paired sampling error

phi is the angle of e projected on the flow-gradient plane (x, y) from the
flow direction x, in (-90, 90] degrees (Folgar's: the angle to the
cylinders' tangent). Width: the interquartile range of phi over fibers
and window (the core of psi; the rms <phi^2>^(1/2) is also written, but
it is set by the few tumbling fibers of either). The
Jeffery reference: p(t) = exp(K t) p0/|exp(K t) p0|, K = W + lambda E of
u = (gdot y, 0, 0), lambda = (re^2 - 1)/(re^2 + 1), re the model's
effective aspect ratio (beadChain: sqrt((N_b^2 + 1)/2), N_b = round(L/d);
slenderBody: Cox 1.24 rp/sqrt(ln rp)): the exact orbit of each fiber's
initial e. Sampling error of the width difference
IQR_fibers - IQR_Jeffery: the standard deviation of that difference over
2000 bootstrap resamples of the N fibers (a fiber's samples in the window
drawn together, paired between the two, fixed seed): the fibers are the
independent samples (contacts correlate neighbours, which this does not
count); z = difference/error.

Usage: shearCellPost.py [--window s0 s1] [--model beadChain] CASE...
       (window: strain; default the second half of each run)"""
import argparse
import json
import math
import os
import re
import sys

import numpy as np

GDOT = 0.5


def readDict(case):
    text = open(f"{case}/system/fiberSeedDict").read()
    m = re.search(r"min\s*\(([^)]*)\)\s*;\s*max\s*\(([^)]*)\)", text)
    lo = np.array([float(v) for v in m.group(1).split()])
    hi = np.array([float(v) for v in m.group(2).split()])
    d = float(re.search(r"diameter\s*\{[^}]*value\s+([-+0-9.eE]+)", text).group(1))
    L = float(re.search(r"length\s*\{[^}]*value\s+([-+0-9.eE]+)", text).group(1))
    props = open(f"{case}/constant/fiberCloudProperties").read()
    model = re.search(r"hydrodynamics\s*\{\s*model\s+(\w+)", props).group(1)
    return lo, hi, d, L, model


def effectiveRe(model, L, d):
    rp = L/d
    if model == "beadChain":
        n = max(1, round(rp))
        return math.sqrt((n*n + 1)/2)
    return 1.24*rp/math.sqrt(math.log(rp))


def readOrientations(case):
    f = f"{case}/postProcessing/fiberCloud/0/orientations.dat"
    a = np.loadtxt(f, comments="#")
    t = a[:, 0]
    times = np.unique(t)
    ids = np.unique(a[:, 1]).astype(int)
    e = np.full((len(times), len(ids), 3), np.nan)
    it = np.searchsorted(times, t)
    jf = np.searchsorted(ids, a[:, 1].astype(int))
    e[it, jf] = a[:, 3:6]
    return times, ids, e


def jeffery(e0, t, re):
    """Exact Jeffery orbits of the unit vectors e0 (N, 3) at times t"""
    lam = (re*re - 1)/(re*re + 1)
    a = GDOT*(1 + lam)/2
    b = GDOT*(1 - lam)/2
    w = math.sqrt(a*b)
    out = np.empty((len(t), len(e0), 3))
    for k, tk in enumerate(t):
        c, s = math.cos(w*tk), math.sin(w*tk)
        x = c*e0[:, 0] + math.sqrt(a/b)*s*e0[:, 1]
        y = -math.sqrt(b/a)*s*e0[:, 0] + c*e0[:, 1]
        q = np.stack([x, y, e0[:, 2]], axis=1)
        out[k] = q/np.linalg.norm(q, axis=1)[:, None]
    return out


def phiOf(e):
    """Projected angle from x in (-90, 90] degrees"""
    phi = np.degrees(np.arctan2(e[..., 1], e[..., 0]))
    phi = np.where(phi > 90, phi - 180, phi)
    return np.where(phi <= -90, phi + 180, phi)


def iqr(phi):
    q = np.percentile(phi, [25, 75])
    return q[1] - q[0]


def iqrWidths(phiS, phiJ, nBoot=2000, seed=1):
    """Interquartile widths of psi (fibers, Jeffery; phi: times x
    fibers) and the standard error of their difference: a bootstrap over
    the fibers (each fiber's samples in the window kept together, so the
    correlation in time is kept; the same draws for both, paired)"""
    rng = np.random.default_rng(seed)
    n = phiS.shape[1]
    d = np.empty(nBoot)
    for b in range(nBoot):
        k = rng.integers(0, n, n)
        d[b] = iqr(phiS[:, k]) - iqr(phiJ[:, k])
    return iqr(phiS), iqr(phiJ), d.std(ddof=1)


def logContacts(case):
    """(strain, segment pairs in the cut-off, fiber pairs, wall contacts)
    from the progress lines; fiber pairs -1 where the log predates them"""
    rows = []
    pat = re.compile(r"time ([-+0-9.eE]+), fibers \d+, segments \d+, "
                     r"contacts (\d+) (?:\(segment pairs in the cut-off, "
                     r"(\d+) fiber pairs\) )?\(\+ (\d+) wall\)")
    nLines = 0
    for line in open(f"{case}/log.fiberFoam"):
        nLines += ", contacts " in line
        m = pat.search(line)
        if m:
            rows.append((GDOT*float(m.group(1)), int(m.group(2)),
                         int(m.group(3) or -1), int(m.group(4))))
    if nLines and not rows:
        # (an empty contacts.csv would plot nothing, silently)
        sys.exit(f"shearCellPost: {case}/log.fiberFoam has {nLines} progress"
                 " lines with contacts, none in the expected format")
    return rows


def readField(path):
    text = open(path).read()
    body = text[text.index("}", text.index("FoamFile")) + 1:]
    m = re.search(r"(\d+)\s*([({])", body)
    n = int(m.group(1))
    if m.group(2) == "{":
        inner = body[m.end():body.index("}", m.end())]
        vals = [float(v) for v in inner.replace("(", " ").replace(")", " ").split()]
        arr = np.tile(vals, (n, 1))
        return arr[:, 0] if len(vals) == 1 else arr
    inner = body[m.end():body.rindex(")")]
    arr = np.array([float(v) for v in
                    inner.replace("(", " ").replace(")", " ").split()])
    return arr if arr.size == n else arr.reshape(n, -1)


def writtenTimes(case):
    out = []
    for d in os.listdir(case):
        try:
            t = float(d)
        except ValueError:
            continue
        if os.path.isdir(f"{case}/{d}/lagrangian/fiberCloud"):
            out.append((t, d))
    return sorted(out)


def segDistances(x0, p, l, i, j):
    """Axis distances of segment pairs (i, j) (vectorised Ericson 5.1.9);
    x0, p, l already in the pair's image"""
    d1 = p[i]*l[i][:, None]
    d2 = p[j]*l[j][:, None]
    r = x0[i] - x0[j]
    a = (d1*d1).sum(1)
    e = (d2*d2).sum(1)
    f = (d2*r).sum(1)
    c = (d1*r).sum(1)
    b = (d1*d2).sum(1)
    den = a*e - b*b
    s = np.where(den > 1e-14*a*e, np.clip((b*f - c*e)/np.where(den > 0, den, 1), 0, 1), 0)
    t = (b*s + f)/e
    s = np.where(t < 0, np.clip(-c/a, 0, 1), np.where(t > 1, np.clip((b - c)/a, 0, 1), s))
    t = np.clip(t, 0, 1)
    g = x0[i] + d1*s[:, None] - x0[j] - d2*t[:, None]
    return np.linalg.norm(g, axis=1)


def cloudChecks(case, lo, hi, a):
    """Per written time: strain, segments, total length, hinges beyond the
    walls, parked segments, closest fiber-fiber and fiber-wall gap / a"""
    from scipy.spatial import cKDTree
    span = hi - lo
    rows = []
    for t, name in writtenTimes(case):
        d = f"{case}/{name}/lagrangian/fiberCloud"
        fid = readField(f"{d}/fiberId").astype(int)
        x0 = readField(f"{d}/startHinge").reshape(-1, 3)
        p = readField(f"{d}/direction").reshape(-1, 3)
        l = readField(f"{d}/length")
        st = readField(f"{d}/status").astype(int)
        x1 = x0 + p*l[:, None]
        yMax = np.maximum(np.abs(x0[:, 1]), np.abs(x1[:, 1]))
        beyond = int((yMax > hi[1]).sum())
        wallGap = (hi[1] - yMax).min()/a - 1
        # Centres wrapped into the box along x and z for the tree
        c = 0.5*(x0 + x1)
        shift = np.zeros_like(c)
        for k in (0, 2):
            shift[:, k] = -span[k]*np.floor((c[:, k] - lo[k])/span[k])
        c = c + shift
        x0w = x0 + shift
        box = np.array([span[0], 1e3*span[1], span[2]])
        cc = c - np.array([lo[0], lo[1] - 1e2*span[1], lo[2]])
        cc[:, 0] = np.mod(cc[:, 0], span[0])
        cc[:, 2] = np.mod(cc[:, 2], span[2])
        tree = cKDTree(cc, boxsize=box)
        pairs = tree.query_pairs(l.max() + 2*a + 1e-12, output_type="ndarray")
        pairs = pairs[fid[pairs[:, 0]] != fid[pairs[:, 1]]]
        gap = np.nan
        if len(pairs):
            i, j = pairs[:, 0], pairs[:, 1]
            im = np.zeros((len(i), 3))
            for k in (0, 2):
                dk = c[i, k] - c[j, k]
                im[:, k] = span[k]*np.round(dk/span[k])
            x0j = x0w.copy()
            dist = segDistances(np.concatenate([x0w[i], x0w[j] + im]),
                                np.concatenate([p[i], p[j]]),
                                np.concatenate([l[i], l[j]]),
                                np.arange(len(i)), np.arange(len(i), 2*len(i)))
            gap = dist.min()/a - 2
            del x0j
        rows.append((GDOT*t, len(fid), float(l.sum()), beyond,
                     int((st != 0).sum() if st.size else 0), float(gap),
                     float(wallGap)))
    return rows


def analyse(case, window, modelArg):
    lo, hi, d, L, model = readDict(case)
    model = modelArg or model
    a = d/2
    re_ = effectiveRe(model, L, d)
    times, ids, e = readOrientations(case)
    strain = GDOT*times
    A = np.einsum("tfi,tfj->tij", e, e)/e.shape[1]
    np.savetxt(f"{case}/A.csv", np.column_stack(
        [strain] + [A[:, i, j] for i, j in ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))]),
        delimiter=",", header="strain,Axx,Axy,Axz,Ayy,Ayz,Azz", comments="")
    s0, s1 = window if window else (0.5*strain[-1], strain[-1])
    sel = (strain >= s0 - 1e-9) & (strain <= s1 + 1e-9)
    ej = jeffery(e[0], times[sel], re_)
    phiS = phiOf(e[sel])
    phiJ = phiOf(ej)
    bins = np.linspace(-90, 90, 19)
    hS = np.histogram(phiS.ravel(), bins=bins, density=True)[0]
    hJ = np.histogram(phiJ.ravel(), bins=bins, density=True)[0]
    np.savetxt(f"{case}/psi.csv", np.column_stack(
        [0.5*(bins[1:] + bins[:-1]), hS, hJ]), delimiter=",",
        header="phiDeg,psiFibers,psiJeffery", comments="")
    dS = (phiS**2).mean(axis=0)
    dJ = (phiJ**2).mean(axis=0)
    n = phiS.shape[1]
    iqrS, iqrJ, se = iqrWidths(phiS, phiJ)
    AJ = np.einsum("tfi,tfj->tij", ej, ej)/ej.shape[1]
    contacts = logContacts(case)
    np.savetxt(f"{case}/contacts.csv", np.array(contacts).reshape(-1, 4),
               delimiter=",",
               header="strain,segmentPairsInCutoff,fiberPairs,wallContacts",
               comments="")
    checks = cloudChecks(case, lo, hi, a)
    np.savetxt(f"{case}/checks.csv", np.array(checks), delimiter=",",
               header="strain,segments,totalLength,hingesBeyondWalls,"
               "segmentsNotActive,minFiberGapOverA,minWallGapOverA", comments="")
    return {
        "case": case, "model": model, "re": re_, "fibers": int(n),
        "window": [float(s0), float(s1)], "samples": int(sel.sum()),
        "iqrFibersDeg": float(iqrS), "iqrJefferyDeg": float(iqrJ),
        "iqrDiffDeg": float(iqrS - iqrJ), "sampleErrorDeg": float(se),
        "z": float((iqrS - iqrJ)/se) if se > 0 else float("inf"),
        "rmsFibersDeg": float(math.sqrt(dS.mean())),
        "rmsJefferyDeg": float(math.sqrt(dJ.mean())),
        "AxxWindow": float(A[sel, 0, 0].mean()),
        "AxxJefferyWindow": float(AJ[:, 0, 0].mean()),
        "segments": [int(checks[0][1]), int(min(r[1] for r in checks)),
                     int(max(r[1] for r in checks))],
        "lengthChange": float(max(abs(r[2] - checks[0][2]) for r in checks)),
        "length0": float(checks[0][2]),
        "hingesBeyondWalls": int(max(r[3] for r in checks)),
        "segmentsNotActive": int(max(r[4] for r in checks)),
        "minFiberGapOverA": float(np.nanmin([r[5] for r in checks])),
        "minWallGapOverA": float(min(r[6] for r in checks)),
    }


def plots(results):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, len(results), figsize=(5*len(results), 4),
                           squeeze=False)
    for k, r in enumerate(results):
        A = np.loadtxt(f"{r['case']}/A.csv", delimiter=",", skiprows=1)
        for col, name in ((1, "A11"), (4, "A22"), (6, "A33"), (2, "A12")):
            ax[0, k].plot(A[:, 0], A[:, col], label=name)
        ax[0, k].set_title(os.path.basename(os.path.normpath(r["case"])))
        ax[0, k].set_xlabel("strain")
        ax[0, k].legend()
    fig.tight_layout()
    fig.savefig("orientationTensor.png", dpi=100)
    fig, ax = plt.subplots(1, len(results), figsize=(5*len(results), 4),
                           squeeze=False)
    for k, r in enumerate(results):
        P = np.loadtxt(f"{r['case']}/psi.csv", delimiter=",", skiprows=1)
        ax[0, k].bar(P[:, 0], P[:, 1], width=9, alpha=0.6, label="fibers")
        ax[0, k].step(P[:, 0], P[:, 2], where="mid", color="k",
                      label="Jeffery, same start")
        ax[0, k].set_xlabel("phi [deg]")
        ax[0, k].set_title("%s, strain %.3g-%.3g" % (
            os.path.basename(os.path.normpath(r["case"])), *r["window"]))
        ax[0, k].legend()
    fig.tight_layout()
    fig.savefig("psi.png", dpi=100)
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for r in results:
        name = os.path.basename(os.path.normpath(r["case"]))
        C = np.loadtxt(f"{r['case']}/contacts.csv", delimiter=",", skiprows=1, ndmin=2)
        if C.size:
            ax[0].plot(C[:, 0], C[:, 1], label=name + " segment pairs")
            if (C[:, 2] >= 0).all():
                ax[0].plot(C[:, 0], C[:, 2], ":", label=name + " fiber pairs")
        K = np.loadtxt(f"{r['case']}/checks.csv", delimiter=",", skiprows=1, ndmin=2)
        ax[1].plot(K[:, 0], K[:, 5], label=name + " fiber-fiber")
        ax[1].plot(K[:, 0], K[:, 6], "--", label=name + " wall")
    ax[0].set_xlabel("strain")
    ax[0].set_ylabel("pairs in the contact cut-off")
    ax[1].set_xlabel("strain")
    ax[1].set_ylabel("closest surface gap / a")
    ax[0].legend()
    ax[1].legend()
    fig.tight_layout()
    fig.savefig("contacts.png", dpi=100)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("cases", nargs="+")
    ap.add_argument("--window", type=float, nargs=2)
    ap.add_argument("--model")
    ap.add_argument("--noPlots", action="store_true")
    a = ap.parse_args()
    results = [analyse(c, a.window, a.model) for c in a.cases]
    for r in results:
        print(json.dumps(r))
    with open("summary.json", "w") as f:
        json.dump(results, f, indent=1)
    if not a.noPlots:
        plots(results)
    return 0


if __name__ == "__main__":
    sys.exit(main())
