#!/usr/bin/python3
"""Checks the fibersInBox run: every .vtp that foamToVTK wrote for the cloud
has one point per segment (segments = hinge rows - fibers in the CSV), the
cloud's arrays, and the segment geometry of the CSV."""
import base64
import csv
import glob
import math
import re
import sys
import xml.etree.ElementTree as ET

import numpy as np

case = sys.argv[1]

# The CSV: segments and their centres
hinges = {}
with open(f"{case}/constant/fibers.csv") as f:
    for row in csv.reader(line for line in f if not line.startswith('#')):
        if not row or row[0] == 'fiberId':
            continue
        hinges.setdefault(int(row[0]), []).append([float(v) for v in row[1:4]])
nSegments = sum(len(h) - 1 for h in hinges.values())
length = sum(math.dist(h[i], h[i + 1]) for h in hinges.values() for i in range(len(h) - 1))

failures = []
vtps = sorted(glob.glob(f"{case}/VTK/lagrangian/fiberCloud/*.vtp"))
if len(vtps) < 3:   # times 0, 0.005, 0.01
    failures.append(f"expected 3 .vtp files, found {len(vtps)}")
centres = np.array([[(a + b) / 2 for a, b in zip(h[i], h[i + 1])]
                    for h in hinges.values() for i in range(len(h) - 1)])


def dataArray(node):
    """Decode a foamToVTK binary DataArray: base64 of a UInt64 byte count + data"""
    raw = base64.b64decode(node.text.strip())
    dtype = {"Float32": np.float32, "Float64": np.float64, "Int32": np.int32}[node.get("type")]
    return np.frombuffer(raw[8:], dtype=dtype)


for vtp in vtps:
    piece = ET.parse(vtp).getroot().find("PolyData/Piece")
    if piece is None:
        failures.append(f"{vtp}: no PolyData/Piece")
        continue
    nPoints = int(piece.get("NumberOfPoints"))
    if nPoints != nSegments:
        failures.append(f"{vtp}: {nPoints} points, expected {nSegments} segments")
        continue
    arrays = {a.get("Name"): a for a in piece.iter("DataArray")}
    for name in ("fiberId", "segmentIndex", "direction", "length", "diameter"):
        if name not in arrays:
            failures.append(f"{vtp}: no array {name}")
    # Points are the segment centres; Float32 carries a relative error of
    # 2^-24 = 6e-8 of coordinates ~1e-3 m: allow 1e-10 m
    points = dataArray(arrays["Points"]).reshape(-1, 3)
    err = np.abs(points - centres).max()
    if err > 1e-10:
        failures.append(f"{vtp}: points differ from the segment centres by {err:g} m")

# The log states the cloud it read: segments and total length (to 10 digits)
log = open(f"{case}/log.fiberFoam").read()
m = re.search(r"(\d+) fibers, (\d+) segments, total length (\S+) m", log)
if not m:
    failures.append("log.fiberFoam does not report the cloud")
else:
    if int(m.group(1)) != len(hinges) or int(m.group(2)) != nSegments:
        failures.append(f"log.fiberFoam: {m.group(1)} fibers {m.group(2)} segments, "
                        f"expected {len(hinges)} and {nSegments}")
    # the log prints 6 significant digits
    if abs(float(m.group(3)) - length) > 1e-5 * length:
        failures.append(f"total length {m.group(3)} != {length}")

for f in failures:
    print("FAIL:", f)
print(f"{len(vtps)} vtp files, {nSegments} segments each expected:",
      "OK" if not failures else "FAILED")
sys.exit(1 if failures else 0)
