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

import numpy as np

import foamCase as fc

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
        """The flow case: the Poiseuille channel, U exact at the centres"""
        shutil.rmtree(flow, ignore_errors=True)
        os.makedirs(f"{flow}/system")
        os.makedirs(f"{flow}/0")
        os.makedirs(f"{flow}/constant")
        h = 2.0/n
        with open(f"{flow}/system/blockMeshDict", "w") as f:
            f.write(fc.header("dictionary", "system", "blockMeshDict") + f"""
scale 1;
vertices ((0 -1 -0.05) (2 -1 -0.05) (2 1 -0.05) (0 1 -0.05)
          (0 -1 0.05) (2 -1 0.05) (2 1 0.05) (0 1 0.05));
blocks (hex (0 1 2 3 4 5 6 7) ({n} {n} 1) simpleGrading (1 1 1));
edges ();
boundary
(
    top {{ type wall; faces ((3 7 6 2)); }}
    bottom {{ type wall; faces ((1 5 4 0)); }}
    left {{ type cyclic; neighbourPatch right; faces ((0 4 7 3)); }}
    right {{ type cyclic; neighbourPatch left; faces ((2 6 5 1)); }}
    frontAndBack {{ type empty; faces ((0 3 2 1) (4 5 6 7)); }}
);
mergePatchPairs ();
""")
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
        with open(f"{flow}/0/U", "w") as f:
            f.write(fc.header("volVectorField", "0", "U"))
            f.write(f"dimensions [0 1 -1 0 0 0 0];\ninternalField nonuniform List<vector>\n{n*n}\n(\n")
            for j in range(n):
                y = -1 + (j + 0.5)*h
                f.write(f"({1 - y*y!r} 0 0)\n"*n)
            f.write(");\nboundaryField\n{\n"
                    "    top { type fixedValue; value uniform (0 0 0); }\n"
                    "    bottom { type fixedValue; value uniform (0 0 0); }\n"
                    "    left { type cyclic; }\n    right { type cyclic; }\n"
                    "    frontAndBack { type empty; }\n}\n")
