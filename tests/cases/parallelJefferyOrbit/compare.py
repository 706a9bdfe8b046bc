#!/usr/bin/python3
"""Compares the cloud of two cases at given times, value by value.

    compare.py <caseA> <caseB> <time>...

For each time, every field file of <case>/<time>/lagrangian/fiberCloud of
caseA is read with its header stripped, and each number must equal caseB's
exactly (as doubles: no tolerance; -0 equals 0). The counts of numbers
that differ only in the sign of a zero are printed (they are allowed: a
signed zero is not a different value, and no later result depends on it,
see docs/parallel.md). The positions file is left out (it holds the cell
and tet indices of the mesh that wrote it); coordinates holds the same
positions as barycentric coordinates of the reconstructed mesh and is
compared. The particles are matched by (fiberId, segmentIndex): the order
of a reconstructed cloud is that of the processors. With --tol TOL numbers
may differ by TOL times the scale of their field, the largest magnitude
in it or the one given by --scale FIELD=VALUE (for runs whose flows differ
in round-off; the caller states why), and coordinates is left out (the
same point may lie in another tet of the reconstructed mesh); the largest
difference is printed. --skip NAME[,NAME] leaves those fields out too;
--abs FIELD=TOL compares that field within the absolute difference TOL
(the caller states why) and prints its largest difference.
Exit status 1 on the first difference beyond it,
with the file and index.
"""
import os
import re
import sys

NUM = re.compile(r"[-+]?(?:\d+\.?\d*(?:[eE][-+]?\d+)?|nan|inf)")


def numbers(path):
    text = open(path, errors="replace").read()
    # Header: the FoamFile dictionary; after it the values
    i = text.find("FoamFile")
    if i >= 0:
        text = text[text.index("}", i) + 1:]
    text = re.sub(r"//.*", "", text)
    return NUM.findall(text)


def byParticle(d, name):
    """The numbers of field name, one list per particle, in the order of
    (fiberId, segmentIndex)"""
    ids = [int(x) for x in numbers(os.path.join(d, "fiberId"))[1:]]
    seg = [int(x) for x in numbers(os.path.join(d, "segmentIndex"))[1:]]
    vals = numbers(os.path.join(d, name))[1:]   # after the list size
    n = len(ids)
    if len(vals) == 1:
        vals = vals*n                           # a uniform list: n{value}
    if n == 0 or len(vals) % n:
        sys.exit(f"compare.py: {d}/{name}: {len(vals)} numbers for {n} particles")
    m = len(vals)//n
    order = sorted(range(n), key=lambda i: (ids[i], seg[i]))
    return [vals[i*m:(i + 1)*m] for i in order]


def main():
    args = sys.argv[1:]
    tol = 0.0
    scales = {}
    extra = ()
    absTol = {}
    while args[:1] in (["--tol"], ["--scale"], ["--skip"], ["--abs"]):
        if args[0] == "--tol":
            tol = float(args[1])
        elif args[0] == "--skip":
            extra = tuple(args[1].split(","))
        elif args[0] == "--abs":
            field, value = args[1].split("=")
            absTol[field] = float(value)
        else:
            field, value = args[1].split("=")
            scales[field] = float(value)
        args = args[2:]
    a, b, times = args[0], args[1], args[2:]
    signedZeros = 0
    nValues = 0
    worst = 0.0
    worstAbs = {}
    for t in times:
        da = os.path.join(a, t, "lagrangian", "fiberCloud")
        db = os.path.join(b, t, "lagrangian", "fiberCloud")
        skip = ("positions", "coordinates") if tol > 0 else ("positions",)
        skip += extra
        names = sorted(n for n in os.listdir(da) if n not in skip)
        if not names:
            sys.exit(f"compare.py: no fields in {da}")
        for n in names:
            pa, pb = byParticle(da, n), byParticle(db, n)
            if len(pa) != len(pb) or any(len(x) != len(y) for x, y in zip(pa, pb)):
                sys.exit(f"compare.py: {t}/{n}: different sizes")
            va = [x for p in pa for x in p]
            vb = [x for p in pb for x in p]
            scale = scales.get(n, max([abs(float(x)) for x in va] + [0.0]))
            for k, (x, y) in enumerate(zip(va, vb)):
                d = abs(float(x) - float(y))
                if n in absTol:
                    if d > absTol[n]:
                        sys.exit(f"compare.py: {t}/{n}: number {k}: {x} vs {y}"
                                 f" (difference {d:.3g} > {absTol[n]:g})")
                    worstAbs[n] = max(worstAbs.get(n, 0.0), d)
                    continue
                if d > tol*scale:
                    sys.exit(f"compare.py: {t}/{n}: number {k}: {x} vs {y}"
                             f" (difference {d:.3g} > {tol:g} x {scale:.3g})")
                if scale > 0:
                    worst = max(worst, d/scale)
                if x != y and d == 0:
                    signedZeros += 1
            nValues += len(va)
    print(f"compare.py: {a} and {b} equal at times {' '.join(times)}"
          f" (tolerance {tol:g}): {nValues} numbers, {signedZeros} differ"
          f" only in the sign of a zero, largest relative difference {worst:.3g}"
          + "".join(f"; {n}: largest difference {d:.3g} (allowed {absTol[n]:g})"
                    for n, d in worstAbs.items()))


main()
