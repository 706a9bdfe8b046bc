#!/usr/bin/env python3
"""Contact diagnostics of the compressionMolding clouds (numpy + scipy).

    contactStats.py <case> [<case> ...]   ->  contacts.csv, printed table

From the written states (the law of docs/core-contact.md section 2, with
the case's Aev, Bev, cut-off and the excluded hinge neighbours): per write,
the segment pairs inside the cut-off and the fiber pairs they join, the
largest and the summed pair load (in Aev), the load-weighted mean |n_x|,
|n_z| of the contact normals, and the spreading virials
W_x = sum (xc_B - xc_A) F_x, W_z likewise (xc the bundle centres, F the
normal force on B): W_x > 0 pushes the bundle centres apart along the
flow (the cloud spreads more, the edges fill), W_x < 0 holds them back.
Friction loads are not in the state (they need the slip history) and are
not in W_x; WxFriction = -mu sum F |xc_B - xc_A| estimates their virial
for full sliding along x (the slip between crossing bundles is about
hdot/h (x_A - x_B) e_x). The wall contacts are not included.
"""
import csv
import math
import re
import sys

import numpy as np
from scipy.spatial import cKDTree

import smc

MU = 0.5    # the friction setting's Coulomb coefficient


def lawOf(case):
    """Aev [N], Bev, cut-off h_c (gap ratio) from the case's log"""
    log = open(f"{case}/log.fiberFoam").read()
    m = re.search(r"contact Aev ([0-9.eE+-]+) N, Bev ([0-9.eE+-]+), cutoff ([0-9.eE+-]+)", log)
    if m is None:
        raise SystemExit(f"{case}/log.fiberFoam: no contact law line")
    return tuple(float(v) for v in m.groups())


def closest(p1, d1, p2, d2):
    """Closest points of the segments p1 + s d1, p2 + t d2 (s, t in [0, 1])"""
    r = p1 - p2
    a = (d1*d1).sum(1)
    e = (d2*d2).sum(1)
    b = (d1*d2).sum(1)
    c = (d1*r).sum(1)
    f = (d2*r).sum(1)
    den = a*e - b*b
    s = np.where(den > 1e-14*a*e, np.clip((b*f - c*e)/np.where(den > 0, den, 1), 0, 1), 0)
    t = (b*s + f)/e
    s = np.where(t < 0, np.clip(-c/a, 0, 1), np.where(t > 1, np.clip((b - c)/a, 0, 1), s))
    t = np.clip(t, 0, 1)
    return p1 + s[:, None]*d1, p2 + t[:, None]*d2


def stats(cloud, Aev, Bev, hc):
    ids = cloud["fiberId"].astype(int)
    k = cloud["segmentIndex"].astype(int)
    p = cloud["startHinge"]
    d = cloud["length"][:, None]*cloud["direction"]
    a = 0.5*cloud["diameter"].max()
    lmax = cloud["length"].max()
    pairs = cKDTree(cloud["mid"]).query_pairs(lmax + (2 + hc)*a, output_type="ndarray")
    i, j = pairs[:, 0], pairs[:, 1]
    keep = (ids[i] != ids[j]) | (np.abs(k[i] - k[j]) > 1)
    i, j = i[keep], j[keep]
    P, Q = closest(p[i], d[i], p[j], d[j])
    G = Q - P
    r = np.linalg.norm(G, axis=1)
    h = r/a - 2
    inside = h < hc
    i, j, G, r, h = i[inside], j[inside], G[inside], r[inside], h[inside]
    F = Aev*(np.exp(-Bev*np.maximum(h, -2)) - math.exp(-Bev*hc))
    n = G/r[:, None]
    # bundle centres
    nf = ids.max() + 1
    cnt = np.bincount(ids, minlength=nf)
    xc = np.stack([np.bincount(ids, cloud["mid"][:, q], nf)/np.maximum(cnt, 1)
                   for q in range(3)], axis=1)
    dx = xc[ids[j]] - xc[ids[i]]
    fb = F[:, None]*n
    fiberPairs = len({(min(u, v), max(u, v)) for u, v in zip(ids[i], ids[j]) if u != v})
    Fs = F.sum() if len(F) else 1.0
    return dict(segmentPairs=len(F), fiberPairs=fiberPairs,
                maxLoad_Aev=float(F.max()/Aev) if len(F) else 0.0,
                sumLoad_Aev=float(F.sum()/Aev),
                minGap_a=float(h.min()) if len(h) else float("nan"),
                nx=float((F*np.abs(n[:, 0])).sum()/Fs),
                nz=float((F*np.abs(n[:, 2])).sum()/Fs),
                Wx=float((dx[:, 0]*fb[:, 0]).sum()), Wz=float((dx[:, 2]*fb[:, 2]).sum()),
                WxFriction=float(-MU*(F*np.abs(dx[:, 0])).sum()))


def main():
    rows = []
    for case in sys.argv[1:]:
        Aev, Bev, hc = lawOf(case)
        for t, cov in smc.COVERAGES:
            c = smc.readCloud(case, smc.timeName(case, t))
            rows.append(dict(case=case, coverage=cov, time=t, **stats(c, Aev, Bev, hc)))
    with open("contacts.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    for r in rows:
        print(f"{r['case']:>16s} {r['coverage']:3d} %: {r['segmentPairs']:6d} segment pairs,"
              f" {r['fiberPairs']:6d} fiber pairs, load max {r['maxLoad_Aev']:.3g} sum"
              f" {r['sumLoad_Aev']:.4g} Aev, min gap {r['minGap_a']:.3f} a,"
              f" <|n_x|> {r['nx']:.3f} <|n_z|> {r['nz']:.3f}, W_x {r['Wx']:.3e}"
              f" W_z {r['Wz']:.3e} N m, friction estimate {r['WxFriction']:.3e} N m")


if __name__ == "__main__":
    main()
