#!/usr/bin/python3
"""outletPatches. default: the log states the outlets (outlet only: not the
inlet, not the tangential patch top); fibers 0 and 1 leave, each a row of
crossings_outlet.csv (x = 1, contour length 0.6, 3 segments); the final
line counts 2 at outlet; the planes: upstream holds fiber 2 at t ~ 0.5,
x = -1, mid fiber 1 at t ~ 0.25, x = 0.25, once each; the faceZone
lowerGate (x = 0.2, y < 0.1) fiber 1 at t ~ 0.2, upperGate (y > 0.1)
none. listed (outletPatches
("in.*")): the inlet is the outlet; fibers 0 and 1 are parked beyond the
patch outlet (status 3), kept whole, not counted as left; one warning; the
progress and final lines count 2 parked; no crossings_outlet.csv."""
import csv
import os
import re
import sys

sys.path.insert(0, sys.argv[2])
from fiberCases import readCloud, times

run = sys.argv[1]
failures = []


def rows(case, name):
    path = f"{case}/postProcessing/fiberCloud/0/crossings_{name}.csv"
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return list(csv.DictReader(f))


# default
case = f"{run}/default"
log = open(f"{case}/log.fiberFoam").read()
m = re.search(r"outlet patches (.*)", log)
if not m or not m.group(1).startswith("1(outlet)"):
    failures.append(f"default: outlet patches line {m.group(0) if m else 'missing'}, expected 1(outlet)")
r = rows(case, "outlet")
if r is None:
    failures.append("default: no crossings_outlet.csv")
else:
    ids = sorted(int(x["fiberId"]) for x in r)
    print("default: crossings_outlet.csv", [(x["time"], x["fiberId"], x["x"]) for x in r])
    if ids != [0, 1]:
        failures.append(f"default: outlet rows for fibers {ids}, expected [0, 1]")
    for x in r:
        if abs(float(x["x"]) - 1) > 1e-9 or abs(float(x["contourLength"]) - 0.6) > 1e-9 \
                or x["nSegments"] != "3":
            failures.append(f"default: outlet row {x}: expected x 1, length 0.6, 3 segments")
if not re.search(r"fibers left per outlet: outlet 2\b", log):
    failures.append("default: no final line 'fibers left per outlet: outlet 2'")
for name, fid, t, x in (("upstream", 2, 0.5, -1.0), ("mid", 1, 0.25, 0.25)):
    r = rows(case, name)
    print(f"default: crossings_{name}.csv", r)
    if not r or len(r) != 1 or int(r[0]["fiberId"]) != fid or r[0]["direction"] != "1" \
            or abs(float(r[0]["time"]) - t) > 0.021 or abs(float(r[0]["x"]) - x) > 1e-9:
        failures.append(f"default: crossings_{name}.csv {r}: expected fiber {fid} once at t ~ {t}, x {x}")
r = rows(case, "lowerGate")
print("default: crossings_lowerGate.csv", r)
if not r or len(r) != 1 or int(r[0]["fiberId"]) != 1 or r[0]["direction"] != "1" \
        or abs(float(r[0]["time"]) - 0.2) > 0.021 or abs(float(r[0]["x"]) - 0.2) > 1e-9 \
        or not -0.5 < float(r[0]["y"]) < 0.1:
    failures.append(f"default: crossings_lowerGate.csv {r}: expected fiber 1 once at t ~ 0.2, x 0.2, y < 0.1")
if rows(case, "upperGate"):
    failures.append(f"default: crossings_upperGate.csv {rows(case, 'upperGate')}: expected no crossing")
if "no outlet (status 3" in log or "parked beyond non-outlet" in log:
    failures.append("default: a fiber reported parked beyond a boundary that is no outlet")

# listed
case = f"{run}/listed"
log = open(f"{case}/log.fiberFoam").read()
m = re.search(r"outlet patches (.*)", log)
if not m or not m.group(1).startswith("1(inlet) (outletPatches)"):
    failures.append(f"listed: outlet patches line {m.group(0) if m else 'missing'}, expected 1(inlet)")
last = readCloud(case, times(case)[-1])
ids = last["fiberId"].astype(int)
st = last["status"].astype(int)
print("listed: fibers at the end", sorted(set(ids.tolist())), "statuses", st.tolist())
if sorted(set(ids.tolist())) != [0, 1, 2] or len(ids) != 9:
    failures.append("listed: expected all 3 fibers whole at the end")
if not all(st[ids == f].max() == 3 for f in (0, 1)) or (st[ids == 2] != 0).any():
    failures.append("listed: expected fibers 0 and 1 parked (status 3), fiber 2 active")
if re.search(r"fibers left through outlets [1-9]", log):
    failures.append("listed: parked fibers counted as left through outlets")
if log.count("no outlet (status 3") != 1:
    failures.append(f"listed: {log.count('no outlet (status 3')} parked warnings, expected 1")
p = re.findall(r"fibers parked beyond non-outlet boundaries (\d+) \((\d+) in this run\)", log)
if not p or p[-1] != ("2", "2"):
    failures.append(f"listed: progress line parked counts {p[-1:]}, expected 2 (2 in this run)")
if not re.search(r"fibers parked beyond boundaries that are no outlets 2 now, 2 in this run", log):
    failures.append("listed: no final line with 2 parked")
if rows(case, "outlet") is not None:
    failures.append("listed: crossings_outlet.csv written, outlet is no outlet")
for f in failures:
    print("FAILED:", f)
sys.exit(1 if failures else 0)
