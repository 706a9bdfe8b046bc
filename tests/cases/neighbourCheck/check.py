#!/usr/bin/python3
"""No missed contacts: the pairs the Verlet list yields inside the cut-off
against an O(N^2) brute-force search over the same saved states.

Each dump (written by fiberFoam's test hook FIBERFOAM_NEIGHBOUR_DUMP, see
src/fiberCloud/fiberCloud/fiberContactManager.H) holds the segments exactly
as the list saw them at that step (end points, 17 digits) and the list's
pairs closer than the cut-off (i, j and the image shift of j). Here every
pair i < j that is not a same-fiber neighbour (|index difference| <=
nExcluded) is tried at all 3^k periodic images (no minimum-image
assumption) with an independent closest-point computation in numpy.

Exactness: both sides compare the same axis distance with the same
cut-off; the two closest-point codes differ by rounding only (relative
1e-15 of the coordinates, whose magnitude is the box, ~1e-2 m, so ~1e-17 m
against a cut-off of 5e-4 m). Pairs with | |G| - cutoff | < 1e-9 cutoff
are ambiguous by rounding and left out of the comparison (counted); every
other pair must match, image included.

    check.py <dump dir> [--expect-missed]
Without the flag: pass if no dump misses or invents a pair, and the run
covered what the check is for (list reuse, wraps, images on both periodic
axes). With it (a frozen, never rebuilt list): pass if pairs were missed,
i.e. the comparison does fail on a wrong list."""
import glob
import os
import sys

import numpy as np


def closest(p0, q0, p1, q1):
    """Axis distances of segments p0-q0 and p1-q1 (rows): minimise over
    s, t in [0, 1] (clamped normal equations, then the clamped partner)"""
    d0, d1, r = q0 - p0, q1 - p1, p0 - p1
    A = (d0 * d0).sum(1)
    B = (d0 * d1).sum(1)
    E = (d1 * d1).sum(1)
    C = (d0 * r).sum(1)
    F = (d1 * r).sum(1)
    den = A * E - B * B
    par = den <= 1e-12 * A * E
    s = np.where(par, 0.0, np.clip((B * F - C * E) / np.where(par, 1.0, den), 0.0, 1.0))
    t = (B * s + F) / E
    s = np.where(t < 0, np.clip(-C / A, 0.0, 1.0),
                 np.where(t > 1, np.clip((B - C) / A, 0.0, 1.0), s))
    t = np.clip(t, 0.0, 1.0)
    # (t from the clamped s once more: the exact minimiser in all cases)
    t = np.clip((B * s + F) / E, 0.0, 1.0)
    return np.linalg.norm(p0 + d0 * s[:, None] - p1 - d1 * t[:, None], axis=1)


def readDump(path):
    head = {}
    with open(path) as f:
        first = f.readline().split()
        for k in range(1, len(first) - 1, 2):
            head[first[k]] = float(first[k + 1])
        box = f.readline().split()[2:]
        periodic = [int(box[2 * d]) == 1 for d in range(3)]
        length = np.array([float(box[2 * d + 1]) for d in range(3)])
        nSeg = int(f.readline().split()[2].rstrip(":"))
        seg = np.array([f.readline().split() for _ in range(nSeg)], dtype=float)
        nPair = int(f.readline().split()[2].rstrip(":"))
        pairs = np.array([f.readline().split() for _ in range(nPair)],
                         dtype=float).reshape(nPair, 5)
    return head, periodic, length, seg, pairs


def bruteForce(periodic, length, seg, cutoff, nEx):
    """{(i, j, mx, my, mz)} closer than cutoff, and the ambiguous ones"""
    fib, idx = seg[:, 0].astype(int), seg[:, 1].astype(int)
    p, q = seg[:, 2:5], seg[:, 5:8]
    c = 0.5 * (p + q)
    half = 0.5 * np.linalg.norm(q - p, axis=1)
    I, J = np.triu_indices(len(seg), 1)
    keep = ~((fib[I] == fib[J]) & (np.abs(idx[I] - idx[J]) <= nEx))
    I, J = I[keep], J[keep]
    found, ambiguous = set(), set()
    ranges = [(-1, 0, 1) if periodic[d] else (0,) for d in range(3)]
    for mx in ranges[0]:
        for my in ranges[1]:
            for mz in ranges[2]:
                sh = np.array([mx, my, mz]) * length
                # Exact reject: closer than cutoff needs centres within
                # the half lengths plus cutoff
                near = (np.linalg.norm(c[J] + sh - c[I], axis=1)
                        <= half[I] + half[J] + cutoff)
                i, j = I[near], J[near]
                g = closest(p[i], q[i], p[j] + sh, q[j] + sh)
                for a, b, gg in zip(i, j, g):
                    key = (int(a), int(b), mx, my, mz)
                    if abs(gg - cutoff) < 1e-9 * cutoff:
                        ambiguous.add(key)
                    elif gg < cutoff:
                        found.add(key)
    return found, ambiguous


def main():
    dumpDir = sys.argv[1]
    expectMissed = "--expect-missed" in sys.argv[2:]
    files = sorted(glob.glob(os.path.join(dumpDir, "step*.dat")))
    if len(files) < 3:
        print(f"check.py: only {len(files)} dumps in {dumpDir}")
        return 1
    nMissed = nExtra = nAmb = nReuse = nCompared = 0
    imageAxes = set()
    wrapsAtReuse = 0
    for path in files:
        head, periodic, length, seg, pairs = readDump(path)
        cutoff, nEx = head["cutoff"], int(head["nExcluded"])
        listed = set()
        for i, j, sx, sy, sz in pairs:
            m = [int(round(s / length[d])) if periodic[d] else 0
                 for d, s in enumerate((sx, sy, sz))]
            for d in range(3):
                if m[d] != 0:
                    imageAxes.add(d)
            listed.add((int(i), int(j), *m))
        ref, amb = bruteForce(periodic, length, seg, cutoff, nEx)
        missed = ref - listed - amb
        extra = listed - ref - amb
        nMissed += len(missed)
        nExtra += len(extra)
        nAmb += len(amb)
        nCompared += len(ref)
        reuse = int(head["rebuilt"]) == 0
        nReuse += reuse
        if reuse and head["wraps"] > 0:
            wrapsAtReuse += 1
        print(f"{os.path.basename(path)}: {len(ref)} pairs in the cut-off"
              f" (brute force), {len(listed)} listed, missed {len(missed)},"
              f" extra {len(extra)}, ambiguous {len(amb)};"
              f" {'reused' if reuse else 'rebuilt'} list, builds"
              f" {int(head['builds'])}, wraps {int(head['wraps'])}, skin"
              f" {head['skin']:.3e} m")
        for key in sorted(missed)[:5]:
            print(f"    missed {key}")
        for key in sorted(extra)[:5]:
            print(f"    extra {key}")
    print(f"total: {nCompared} pairs compared, missed {nMissed}, extra"
          f" {nExtra}, ambiguous {nAmb}; {nReuse} of {len(files)} dumps on a"
          f" reused list; images on axes {sorted(imageAxes)}")
    if expectMissed:
        if nMissed == 0:
            print("check.py: FAILED: the frozen list missed no pair (the"
                  " comparison would not catch a stale list)")
            return 1
        print(f"check.py: the frozen list missed {nMissed} pairs, as it must")
        return 0
    problems = []
    if nMissed or nExtra:
        problems.append(f"missed {nMissed}, extra {nExtra} pairs")
    if nCompared < 100 * len(files):
        problems.append(f"only {nCompared} pairs in the cut-off: a dilute run tests nothing")
    if nReuse < len(files) // 2:
        problems.append(f"only {nReuse} of {len(files)} dumps on a reused list")
    if wrapsAtReuse == 0:
        problems.append("no dump on a reused list after a wrap through a cyclic face")
    if not {0, 2} <= imageAxes:
        problems.append(f"pairs across images on axes {sorted(imageAxes)} only (want x and z)")
    if problems:
        print("check.py: FAILED: " + "; ".join(problems))
        return 1
    print("check.py: no missed contacts")
    return 0


if __name__ == "__main__":
    sys.exit(main())
