#!/usr/bin/python3
"""The adaptiveTimeStep case test (docs/model.md "Adaptive time stepping").

Plane Poiseuille flow u = 1 - y^2 (the trade study's channel, N = 23,
written exactly at the cell centres, cellPoint), two rigid rods (rp 10,
one segment, slenderBody) at y = 0.5 and y = 0.9: local rates 1 and 1.8
1/s. fiberFoam with adjustTimeStep yes from deltaT 1e-3 to t = 60
(maxStrain 0.01, the default). Checks:
1. the step grows from 1e-3 by at most OpenFOAM's factor 1.2 per step
   (the damping min(1 + 0.1 f, 1.2); 1e-4 for the 6 printed digits of
   the logged deltaT) and settles where the fastest sampled rate times
   deltaT is maxStrain (0.01) or the fastest turn per step is maxRotation
   (0.005 rad): the rod at y = 0.9 samples rates from 1.8 (along x) to
   1.86 (its Gauss points at +-0.05/sqrt(3) across the flow), and
   cellPoint's gradient is first order in h = 2/23 (off by up to
   h |u''| = 0.17); it turns at up to 1.8 re^2/(re^2 + 1) < 1.8 rad/s at
   its flips. So after the growth deltaT lies in
   [min(0.01/(1.86 + 0.17), 0.005/1.8), 0.01/(1.8 - 0.17)];
2. the rod at y = 0.5 keeps Jeffery's period at the local shear (Cox's
   re) to 1e-3 relative: AB2's phase error at gdot dt <= 0.0061 is
   (5/12)(gdot dt)^2 ~ 1.5e-5 per unit strain plus cellPoint's period
   error at N = 23 (4.7e-5, docs/tradeStudy.md): 1e-3 leaves room for the
   sampling of the crossings (records every step);
3. the same case with a fixed deltaT of the settled value gives the same
   period to 1e-4 (both are the same scheme at nearly the same step).
usage: adaptive.py runDir"""
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..", "..", "benchmarks", "tradeStudy"))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..", "..", "benchmarks", "tradeStudy", "scenes"))
import foamCase as fc  # noqa: E402
import poiseuilleScene as ps  # noqa: E402

run = sys.argv[1]
flow = os.path.join(run, "channel")
ps.Poiseuille._flow(flow, 23)
END = 60.0


def case(name, dt, adapt):
    d = os.path.join(run, name)
    chains = [fc.straightChain((0.5 + i, y, 0.0), (1, 0, 0), 0.1, 1)
              for i, y in enumerate((0.5, 0.9))]

    def write(c):
        import shutil
        shutil.copytree(f"{flow}/system", f"{c}/system", dirs_exist_ok=True)
        fc.seedDict(c, 0.01)
        fc.fibersCsv(c, chains)
        fc.properties(c, {
            "material": {"rho": 1000.0, "E": 1e12, "sigmaU": 1e15},
            "hydrodynamics": {"model": "slenderBody"},
            "flowProvider": {"model": "frozen",
                             "frozenCoeffs": {"case": f'"{os.path.abspath(flow)}"',
                                              "time": 0, "interpolation": "cellPoint"}},
            "integrator": {"model": "adamsBashforth2"},
            "bending": {"model": "none"},
            "logInterval": 100000, "orientationInterval": 1})
    r = fc.Run(d, dt, END, write)
    r._prepare(d, END)
    cd = open(f"{d}/system/controlDict").read()
    cd = cd.replace("writeControl timeStep;", "writeControl adjustableRunTime;")
    cd = re.sub(r"writeInterval \d+;", f"writeInterval {END!r};", cd)
    if adapt:
        cd += "adjustTimeStep yes;\nmaxDeltaT 1;\n"
    open(f"{d}/system/controlDict", "w").write(cd)
    rc, _ = fc.cpuRun(["fiberFoam"], d, "log.fiberFoam")
    if rc != 0:
        sys.exit(f"{d}: fiberFoam failed (log.fiberFoam)")
    rec = fc.readOrientations(d)
    t, e, _ = rec[0]
    return d, ps.period(t, e[:, 0])


failures = []
d, Ta = case("adaptive", 1e-3, True)
log = open(f"{d}/log.fiberFoam").read()
if "adjustTimeStep: deltaT from the fibers'" not in log:
    failures.append("no adjustTimeStep line in the log")
dts = [float(x) for x in re.findall(r"^deltaT = (\S+)$", log, re.M)]
if len(dts) < 100:
    failures.append(f"only {len(dts)} deltaT lines")
prev = 1e-3
growth = max(b/a for a, b in zip([prev] + dts[:-1], dts))
lo, hi = min(0.01/(1.86 + 0.17), 0.005/1.8), 0.01/(1.8 - 0.17)
settled = dts[len(dts)//2:]
print(f"adaptive: {len(dts)} steps, deltaT from 1e-3 to {min(settled):.5g} .. {max(settled):.5g} "
      f"(bounds {lo:.5g} .. {hi:.5g}), largest growth per step {growth:.4f}")
if growth > 1.2*(1 + 1e-4):
    failures.append(f"deltaT grew by {growth} in one step (> 1.2)")
if min(settled) < lo or max(settled) > hi:
    failures.append(f"settled deltaT {min(settled)} .. {max(settled)} outside [{lo}, {hi}]")
re_ = fc.coxRe(10)
T0 = 2*math.pi*(re_ + 1/re_)
print(f"rod at y = 0.5: period {Ta:.6f}, Jeffery at the local shear {T0:.6f}, "
      f"rel {Ta/T0 - 1:.2e}")
if abs(Ta/T0 - 1) > 1e-3:
    failures.append(f"period {Ta} off Jeffery's {T0} by more than 1e-3")
_, Tf = case("fixed", sum(settled)/len(settled), False)
print(f"fixed deltaT {sum(settled)/len(settled):.5g}: period {Tf:.6f}, "
      f"adaptive - fixed {Ta/Tf - 1:.2e}")
if abs(Ta/Tf - 1) > 1e-4:
    failures.append(f"adaptive period {Ta} and fixed {Tf} differ by more than 1e-4")
if failures:
    sys.exit("adaptiveTimeStep: " + "; ".join(failures))
print("adaptiveTimeStep: passed")
