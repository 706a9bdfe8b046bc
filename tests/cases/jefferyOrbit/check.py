#!/usr/bin/python3
"""Checks the jefferyOrbit case test: for beadChain and slenderBody, the
Jeffery periods of four rigid fibers (rp 10, 20, 30, 40) in the simpleFoam
Couette flow (flowProvider frozen) against the same fibers in the core's
analytic simple shear (flowProvider analytic), and both against the closed
forms. A fifth fiber (rp 20, like fiber 1) sits at y = 0.25 m and is
carried at 0.25 m/s through the cyclic ends of the 4 m channel (about nine
times): its period and its motion relative to the flow must be those of
fiber 1.

Tolerances:
- frozen vs analytic, 1e-4 relative (the brief asks for 1 %). The
  converged simpleFoam field is u = (y, 0, 0) to 1e-11 m/s (linear Couette
  flow is exact in the finite-volume discretisation; the solver is run to
  a 1e-13 tolerance). interpolationCellPoint reproduces a linear field
  exactly when the point values are exact, which they are here: interior
  points average the eight surrounding cell centres of a uniform mesh,
  wall points take the fixed wall velocity, cyclic points see an
  x-invariant field. Gauss-linear fvc::curl is exact for a linear field on
  this mesh, so Omega = (0, 0, -1/2) and eta = rho nu exactly. The two runs
  therefore see the same flow to ~1e-11 relative, and use the same
  integrator and time step: their periods agree to ~1e-9 (measured ~1e-12).
  1e-4 leaves room for roundoff, and still flags any coupling error (a
  wrong sample point, a wrong Omega sign or factor, a stale cell) which
  changes the period at O(1).
- each run vs the closed form (beadChain: T gdot = sqrt(2) pi (N^2+3)/
  sqrt(N^2+1), N = rp beads; slenderBody: 2 pi (re + 1/re), re Cox),
  1e-3 relative: AB2's accumulated phase error is ~ (5/12)(gdot dt)^2 =
  4e-5 at gdot dt = 0.01 (tests/unit/integrate/JefferyTest.C); the crossing
  times are interpolated linearly between records 0.1 s apart where
  e_x ~ cos(phi) is nearly linear in t (the rotation rate is at its
  maximum there), an O(1e-5) error; the stiff hinges (E/(eta gdot) = 1e9)
  bend < 1e-5 rad, which shifts the period at O(theta^2). Measured:
  2e-6 .. 1e-5.
- rigidity: max hinge angle < 1e-4 rad.
- translation (frozen runs): the centre of a rigid symmetric fiber in a
  linear flow moves with the flow at its centre: fibers 0..3 stay at
  their start, fiber 4 moves by 0.25 t in x (unwrapped over the 4 m
  period). The core's update (first hinge moved by dt v_1, directions
  rotated exactly) leaves an O(dt^2) error of the lever arm per step,
  (L/4)(|w| dt)^2 along -p, first order in dt over the run; measured
  1e-3 L over 140 s at dt = 0.01. Tolerance 5e-3 L. Fiber 4 must drift
  exactly as fiber 1 (same rp, same orbit, only translated, and the
  translation is exact in AB2): 1e-8 m, i.e. the particle tracking through
  the cyclic patches and the relocation back into the mesh lose nothing.
"""
import os
import sys

runDir = sys.argv[1]
sys.path.insert(0, runDir)      # the tutorial's orbits.py
import orbits  # noqa: E402
import numpy as np  # noqa: E402

failures = []
d = None
for model in ("beadChain", "slenderBody"):
    periods = {}
    for provider in ("frozen", "analytic"):
        case = f"{runDir}/fibers-{model}-{provider}"
        d = orbits.readDiameter(case)
        lengths = orbits.readFibers(case)
        records = orbits.readOrientations(case)
        if sorted(records) != sorted(lengths):
            failures.append(f"{case}: orientation records for fibers {sorted(records)},"
                            f" CSV has {sorted(lengths)}")
            continue
        for fid, (t, e, angle) in records.items():
            rp = lengths[fid]/d
            T = orbits.period(t, e[:, 0])
            _, Tth = orbits.theory(model, rp)
            if T is None:
                failures.append(f"{case} fiber {fid} (rp {rp:g}): fewer than two flips")
                continue
            periods[(provider, fid)] = T
            rel = T/Tth - 1
            print(f"{model:>12} {provider:>8} rp {rp:4.0f}: T = {T:.6f}, "
                  f"theory {Tth:.6f}, rel {rel:+.2e}, max hinge angle {angle.max():.1e}")
            if abs(rel) > 1e-3:
                failures.append(f"{case} fiber {fid} (rp {rp:g}): T {T:.6f} vs closed"
                                f" form {Tth:.6f}, rel {rel:.2e} > 1e-3")
            if angle.max() > 1e-4:
                failures.append(f"{case} fiber {fid}: max hinge angle {angle.max():.2e}"
                                " > 1e-4 rad (not rigid)")
    # Translation, frozen run (the one through the cyclic patches)
    case = f"{runDir}/fibers-{model}-frozen"
    records = orbits.readRecords(case)
    drift = {}
    for fid, (t, e, angle, c) in records.items():
        c0 = c[0]
        u = c0[1]       # u = (y, 0, 0) at the centre
        box = 4.0       # the channel's x period
        cx = c0[0] + np.unwrap((c[:, 0] - c0[0])*2*np.pi/box)*box/(2*np.pi)
        drift[fid] = np.column_stack((cx - c0[0] - u*t, c[:, 1] - c0[1], c[:, 2] - c0[2]))
        L = lengths[fid]
        err = np.abs(drift[fid]).max()
        print(f"{model:>12} fiber {fid}: centre moved {cx[-1] - c0[0]:.6f} m in x,"
              f" drift from the flow {err:.2e} m = {err/L:.1e} L")
        if err > 5e-3*L:
            failures.append(f"{case} fiber {fid}: centre drifts {err:.2e} m from the"
                            f" flow > 5e-3 L")
    if 4 in drift and 1 in drift:
        dd = np.abs(drift[4] - drift[1]).max()
        print(f"{model:>12} fiber 4 (through the cyclic patches) vs fiber 1: {dd:.2e} m")
        if dd > 1e-8:
            failures.append(f"{case}: fiber 4 (translating) drifts {dd:.2e} m more than"
                            " fiber 1 (> 1e-8 m): tracking through the cyclic patches")
    else:
        failures.append(f"{case}: no translating fiber 4")

    for (provider, fid), T in periods.items():
        if provider != "frozen" or ("analytic", fid) not in periods:
            continue
        Ta = periods[("analytic", fid)]
        rel = T/Ta - 1
        print(f"{model:>12} fiber {fid}: frozen/analytic - 1 = {rel:+.2e}")
        if abs(rel) > 1e-4:
            failures.append(f"{model} fiber {fid}: frozen T {T:.8f} vs analytic"
                            f" {Ta:.8f}, rel {rel:.2e} > 1e-4")

if failures:
    print("\n".join(failures), file=sys.stderr)
    sys.exit(1)
print("check.py: all periods within tolerance")
