"""Reading and measuring the compressionMolding clouds (numpy only)."""
import math
import os
import re

import numpy as np

H0, SPEED = 9.6e-3, 0.01
COVERAGES = ((0.0, 100), (0.32, 67), (0.48, 50), (0.64, 33))


def readField(path):
    """An ASCII lagrangian IOField as a numpy array"""
    with open(path) as f:
        text = f.read()
    body = text[text.index("}", text.index("FoamFile")) + 1:]
    m = re.search(r"(\d+)\s*([({])", body)
    n = int(m.group(1))
    if m.group(2) == "{":
        inner = body[m.end():body.index("}", m.end())]
        vals = [float(v) for v in inner.replace("(", " ").replace(")", " ").split()]
        a = np.tile(vals, (n, 1))
        return a[:, 0] if len(vals) == 1 else a
    inner = body[m.end():body.rindex(")")]
    a = np.array(inner.replace("(", " ").replace(")", " ").split(), float)
    return a.reshape(n, -1).squeeze(axis=1) if a.size == n else a.reshape(n, -1)


def readCloud(case, time):
    d = f"{case}/{time}/lagrangian/fiberCloud"
    c = {n: readField(f"{d}/{n}") for n in
         ("fiberId", "segmentIndex", "direction", "length", "startHinge",
          "diameter")}
    c["mid"] = c["startHinge"] + 0.5*c["length"][:, None]*c["direction"]
    return c


def timeName(case, t):
    """The time directory of case nearest to t"""
    best = None
    for d in os.listdir(case):
        try:
            v = float(d)
        except ValueError:
            continue
        if os.path.isdir(f"{case}/{d}/lagrangian/fiberCloud") and (
                best is None or abs(v - t) < abs(best[0] - t)):
            best = (v, d)
    if best is None or abs(best[0] - t) > 1e-6:
        raise SystemExit(f"{case}: no cloud written at time {t}")
    return best[1]


def writeCsv(cloud, path, split=False):
    """The hinges as a fiberSeed csv; split: one fiber per segment (the
    particle tracing of the segments' midpoints)"""
    ids, k = cloud["fiberId"].astype(int), cloud["segmentIndex"].astype(int)
    order = np.lexsort((k, ids))
    with open(path, "w") as f:
        f.write("fiberId,x,y,z\n")
        if split:
            for n, i in enumerate(order):
                a = cloud["startHinge"][i]
                b = a + cloud["length"][i]*cloud["direction"][i]
                for x in (a, b):
                    f.write(f"{n},{x[0]!r},{x[1]!r},{x[2]!r}\n")
            return
        prev = None
        for i in order:
            if ids[i] != prev:
                x = cloud["startHinge"][i]
                f.write(f"{ids[i]},{x[0]!r},{x[1]!r},{x[2]!r}\n")
                prev = ids[i]
            x = cloud["startHinge"][i] + cloud["length"][i]*cloud["direction"][i]
            f.write(f"{ids[i]},{x[0]!r},{x[1]!r},{x[2]!r}\n")


def gap(t):
    return H0 - SPEED*t


def volumeProfile(cloud, t, edges, width):
    """Bundle volume fraction against x: segment volume (pi d^2/4 l) binned
    by midpoint, over bin width x charge width x gap h(t)"""
    vol = math.pi/4*cloud["diameter"]**2*cloud["length"]
    V, _ = np.histogram(cloud["mid"][:, 0], bins=edges, weights=vol)
    return V/(np.diff(edges)*width*gap(t))


def edgeFraction(cloud, xEdge):
    """Share of the bundle volume (segment midpoints) beyond |x| > xEdge"""
    vol = math.pi/4*cloud["diameter"]**2*cloud["length"]
    return vol[np.abs(cloud["mid"][:, 0]) > xEdge].sum()/vol.sum()


def perBundle(cloud, xEdge, nSeg, tracer=False):
    """Per bundle, in the order of the bundle ids: its volume, the share of
    its volume (segment midpoints) beyond |x| > xEdge, and the x of its
    centre (volume-weighted mean of the midpoints). The tracer's particles
    are its bundles' segments (writeCsv --split numbers them bundle by
    bundle, nSeg each), so particle n belongs to bundle n // nSeg."""
    ids = cloud["fiberId"].astype(int)
    b = ids//nSeg if tracer else ids
    vol = math.pi/4*cloud["diameter"]**2*cloud["length"]
    n = b.max() + 1
    V = np.bincount(b, vol, n)
    out = np.bincount(b, vol*(np.abs(cloud["mid"][:, 0]) > xEdge), n)
    xc = np.bincount(b, vol*cloud["mid"][:, 0], n)
    keep = V > 0
    return V[keep], out[keep]/V[keep], xc[keep]/V[keep]


def pairedDifference(w, a, b):
    """The weighted mean of a - b over the same bundles (weights w) and its
    standard error from the sampling of the N bundles: the settings start
    from the same state, so the difference is estimated bundle by bundle
    (a paired estimate), sigma^2 = N/(N - 1) sum w_i^2 (d_i - mean)^2 with
    w normalised to sum 1."""
    w = w/w.sum()
    d = a - b
    m = float((w*d).sum())
    N = len(d)
    s = math.sqrt(N/(N - 1)*float((w**2*(d - m)**2).sum()))
    return m, s


def psi(cloud, nBins=18):
    """psi(phi) of the in-plane angle from x, phi in [-pi/2, pi/2),
    length weighted, normalised to integrate to 1"""
    p = cloud["direction"]
    phi = np.arctan2(p[:, 1], p[:, 0])
    phi = (phi + math.pi/2) % math.pi - math.pi/2
    edges = np.linspace(-math.pi/2, math.pi/2, nBins + 1)
    h, _ = np.histogram(phi, bins=edges, weights=cloud["length"])
    return 0.5*(edges[1:] + edges[:-1]), h/(h.sum()*np.diff(edges))


def Axx(cloud):
    p = cloud["direction"][:, :2]
    p = p/np.linalg.norm(p, axis=1)[:, None]
    w = cloud["length"]
    return float((w*p[:, 0]**2).sum()/w.sum())


def latestTime(case):
    ts = [d for d in os.listdir(case)
          if os.path.isdir(f"{case}/{d}/lagrangian/fiberCloud")]
    try:
        return max(ts, key=float)
    except ValueError:
        raise SystemExit(f"{case}: no cloud written")


if __name__ == "__main__":
    import sys
    # smc.py csv <case> <out.csv> [--split]: the latest cloud as hinges
    if len(sys.argv) < 4 or sys.argv[1] != "csv":
        raise SystemExit("usage: smc.py csv <case> <out.csv> [--split]")
    case = sys.argv[2]
    writeCsv(readCloud(case, latestTime(case)), sys.argv[3],
             split="--split" in sys.argv)
