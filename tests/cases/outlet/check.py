#!/usr/bin/python3
"""Outlet: a fiber is removed once all its segment centres are beyond the
outlet (status 2 marks a segment parked there meanwhile). Expected: fibers 0
and 1 removed (first segments parked, then the whole fiber gone), fiber 2
kept whole with status 0; the log counts 2 fibers left through outlets."""
import re
import sys

sys.path.insert(0, sys.argv[2])
from fiberCases import readCloud, times

case = sys.argv[1]
failures = []
sawParked = False
for t in times(case)[1:]:
    c = readCloud(case, t)
    ids = c["fiberId"].astype(int)
    for f in set(ids):
        n = (ids == f).sum()
        if n != 3:
            failures.append(f"time {t}: fiber {f} has {n} segments (a fiber is removed whole)")
    sawParked |= bool((c["status"] == 2).any())
last = readCloud(case, times(case)[-1])
ids = sorted(set(last["fiberId"].astype(int)))
print(f"outlet: fibers left at the end {ids}, statuses {last['status'].astype(int).tolist()}")
if ids != [2] or (last["status"] != 0).any():
    failures.append(f"expected only fiber 2 left, active; found {ids}")
if not sawParked:
    failures.append("no segment parked beyond the outlet (status 2) at any write time")
log = open(f"{case}/log.fiberFoam").read()
counts = re.findall(r"fibers left through outlets (\d+)", log)
if not counts or counts[-1] != "2":
    failures.append(f"log: removed count {counts[-1:] or 'none'}, expected 2")
for f in failures:
    print("FAILED:", f)
sys.exit(1 if failures else 0)
