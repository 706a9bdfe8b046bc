#!/usr/bin/python3
"""Checks the functionObject case test: the rp 10 beadChain fiber advanced
by the fiberCloud function object inside pimpleFoam (Couette, gdot = 1)
must turn with Jeffery's period T gdot = sqrt(2) pi (N^2+3)/sqrt(N^2+1),
N = 10 beads. Tolerance 1e-3 relative, as in tests/cases/jefferyOrbit:
AB2 phase error (5/12)(gdot dt)^2 = 4e-5, crossing interpolation ~1e-5;
the flow is the converged linear Couette profile, which pimpleFoam keeps
to its solver tolerance (1e-13), and interpolationCellPoint is exact for
it. The fiber must sample the flow of each step once: a lag or a double
step would change the period at O(1) or by a factor. The cloud must be
written at the write time 40 into the flow case (lagrangian/fiberCloud/
positions) with the fiber at t = 40, i.e. the last record's segment
directions."""
import os
import sys

runDir = sys.argv[1]
sys.path.insert(0, runDir)
import orbits  # noqa: E402

case = f"{runDir}/transient"
failures = []
rec = orbits.readOrientations(case)
if sorted(rec) != [0]:
    failures.append(f"orientation records for fibers {sorted(rec)}, expected [0]")
else:
    t, e, angle = rec[0]
    T = orbits.period(t, e[:, 0])
    _, Tth = orbits.theory("beadChain", 10)
    if T is None:
        failures.append("fewer than two flips")
    else:
        rel = T/Tth - 1
        print(f"pimpleFoam + fiberCloud: T = {T:.6f}, closed form {Tth:.6f}, rel {rel:+.2e},"
              f" {len(t)} records to t = {t[-1]:g}, max hinge angle {angle.max():.1e}")
        if abs(rel) > 1e-3:
            failures.append(f"period {T:.6f} vs {Tth:.6f} (rel {rel:+.2e} > 1e-3)")
    if abs(t[-1] - 40) > 1e-9:
        failures.append(f"last record at {t[-1]}, expected 40")
pos = f"{case}/40/lagrangian/fiberCloud/positions"
if not os.path.isfile(pos):
    failures.append(f"{pos} missing: the cloud was not written at the write time")
elif sorted(rec) == [0]:
    # The written directions are those of the last step (t = 40), not of
    # the step before (the solver writes before its function objects run)
    import re
    text = open(f"{case}/40/lagrangian/fiberCloud/direction").read()
    first = [float(v) for v in re.search(r"\(\(([^)]*)\)", text).group(1).split()]
    rows = [ln.split() for ln in open(f"{case}/postProcessing/fiberCloud/0/orientations.dat")
            if not ln.startswith("#")]
    last = [float(v) for v in rows[-1][6:9]]
    dev = max(abs(a - b) for a, b in zip(first, last))
    print(f"written direction of segment 0 at t = 40 vs its last record: {dev:.1e}")
    if dev > 1e-9:
        failures.append(f"the cloud written at 40 is not the state at 40 (direction off by {dev:.1e})")
if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("check.py: the function object's fiber turns with Jeffery's period")
