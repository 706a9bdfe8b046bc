"""Trade-study scene: flow interpolation and flow-mesh resolution, in plane
Poiseuille flow u = (1 - y^2, 0, 0) written exactly at the cell centres of
meshes with N = 11, 23, 47, 95 cells across (the set-up of
tests/cases/poiseuilleInterpolation, whose check.py derives the errors:
cellCentreGradient first order, cellPoint second). Two rigid rods rp 10
(one segment, slenderBody, nGauss 2) at y = +-0.5, |gdot| = 1, to strain
60, each 20 times along x (0.1 m apart, no contact model: the copies turn
alike and give the CPU time a loop to measure). Error: |T/T_exact - 1| of the Jeffery period, T_exact gdot = 2 pi (re +
1/re) with Cox's re (the quadratic part of u exerts no torque on the rod)."""
import math
import os
import shutil
import sys

import foamCase as fc

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                                "tests", "cases", "poiseuilleInterpolation"))
import setup  # noqa: E402

D = 0.01


def period(t, ex):
    c = [t[k] - (t[k] - t[k - 1])*ex[k]/(ex[k] - ex[k - 1])
         for k in range(1, len(t)) if (ex[k] < 0) != (ex[k - 1] < 0)]
    return 2*(c[-1] - c[0])/(len(c) - 1) if len(c) >= 2 else None


class Poiseuille:
    name = "poiseuille"
    strain = 60.0

    def knobs(self, quick):
        ns = (11, 23, 47) if quick else (11, 23, 47, 95)
        out = [("interpolation", f"{mode} N {n}", dict(mode=mode, n=n))
               for mode in ("cellPoint", "cellCentreGradient") for n in ns]
        return out + [("accuracy", f"{p} N 23", dict(accuracy=p, n=23, dt=dt))
                      for p, dt in (("fast", 0.05), ("balanced", 0.01), ("accurate", 0.0025))]

    def run(self, work, s):
        n, mode, dt = s["n"], s.get("mode"), s.get("dt", 0.01)
        flow = f"{work}.flow"
        self._flow(flow, n)
        chains = [fc.straightChain((0.05 + 0.1*k, y, 0.0), (1, 0, 0), 10*D, 1)
                  for y in (0.5, -0.5) for k in range(20)]

        def write(case):
            shutil.copytree(f"{flow}/system", f"{case}/system", dirs_exist_ok=True)
            fc.seedDict(case, D)
            fc.fibersCsv(case, chains)
            coeffs = {"case": f'"{os.path.abspath(flow)}"', "time": 0}
            props = {
                "material": {"rho": 1000.0, "E": 1e12, "sigmaU": 1e15},
                "hydrodynamics": {"model": "slenderBody"},
                "flowProvider": {"model": "frozen", "frozenCoeffs": coeffs},
                "bending": {"model": "linearHinge", "linearHingeCoeffs": {"implicit": True}},
                "logInterval": 100000, "orientationInterval": max(1, round(0.1/dt))}
            if "accuracy" in s:     # the preset's own integrator and interpolation
                props["accuracy"] = s["accuracy"]
            else:
                coeffs["interpolation"] = mode
                props["integrator"] = {"model": "adamsBashforth2"}
            fc.properties(case, props)
        r = fc.Run(work, dt, self.strain, write).run()
        if r["ok"]:
            re = fc.coxRe(10)
            T0 = 2*math.pi*(re + 1/re)
            errs = []
            for _, (t, e, _) in fc.readOrientations(work).items():
                T = period(t, e[:, 0])
                errs.append(abs(T/T0 - 1) if T else float("inf"))
            r["error"] = max(errs)
        r.update(measure="|T/T_exact - 1|", strain=self.strain, segments=40,
                 steps=round(self.strain/dt))
        shutil.rmtree(flow, ignore_errors=True)
        return r

    @staticmethod
    def _flow(flow, n):
        """The flow case: the Poiseuille channel of the case test, U exact
        at the centres (tests/cases/poiseuilleInterpolation/setup.py)"""
        shutil.rmtree(flow, ignore_errors=True)
        for d in ("system", "0", "constant"):
            os.makedirs(f"{flow}/{d}")
        setup.mesh(n, flow)
        with open(f"{flow}/system/fvSchemes", "w") as f:
            f.write(fc.FV_SCHEMES)
        with open(f"{flow}/system/fvSolution", "w") as f:
            f.write(fc.FV_SOLUTION)
        fc.controlDict(flow, 1.0, 1.0)
        with open(f"{flow}/constant/transportProperties", "w") as f:
            f.write(fc.header("dictionary", "constant", "transportProperties")
                    + "\ntransportModel Newtonian;\nnu 1;\n")
        rc, _ = fc.cpuRun(["blockMesh"], flow, "log.blockMesh")
        if rc != 0:
            raise RuntimeError(f"{flow}: blockMesh failed")
        setup.velocity(n, flow)
