"""Trade-study scene for sub-cycling in the fiberCloud function object:
the unsteady pimpleFoam channel of tests/cases/functionObject (unsteady.py:
uniform u(t) = 0.3 + 0.2 sin(pi t/2) m/s, one rigid rod, flowProvider live,
AB2), to t = 4 s. Error: max |x_c(t) - x_exact(t)| of the rod centre at
the solver times (x_exact = x0 + U0 t + (A/omega)(1 - cos omega t); the
flow is uniform to 1e-11 m/s where the rod is). Knob: the solver's deltaT
with one fiber step per solver step, against deltaT 0.04 s with 2, 4 and 8
fiber sub-steps (nSubCycles). CPU: the whole pimpleFoam run (flow and
fibers: what sub-cycling saves is flow steps), per second of flow time,
less a one-step run; in the column "per unit strain"."""
import importlib.util
import os
import shutil

import numpy as np

import foamCase as fc

spec = importlib.util.spec_from_file_location(
    "unsteady", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                             "tests", "cases", "functionObject", "unsteady.py"))
unsteady = importlib.util.module_from_spec(spec)
spec.loader.exec_module(unsteady)


class SubCycle:
    name = "subCycling"

    def knobs(self, quick):
        out = [("nSubCycles", f"deltaT {dt:g} x 1", dict(dt=dt, n=1))
               for dt in (0.04, 0.02, 0.01)]
        out += [("nSubCycles", f"deltaT 0.04 x {n}", dict(dt=0.04, n=n)) for n in (2, 4, 8)]
        return out

    def _case(self, case, dt, n, end):
        shutil.rmtree(case, ignore_errors=True)
        extra = [f"nSubCycles {n};"] if n > 1 else []
        unsteady.main(case, repr(dt), extra)
        if end != unsteady.END:
            text = open(f"{case}/system/controlDict").read()
            open(f"{case}/system/controlDict", "w").write(
                text.replace(f"endTime {unsteady.END!r};", f"endTime {end!r};"))
        for app in ("blockMesh", "fiberSeed"):
            rc, _ = fc.cpuRun([app], case, f"log.{app}")
            if rc != 0:
                raise RuntimeError(f"{case}: {app} failed")
        return fc.cpuRun(["pimpleFoam"], case, "log.pimpleFoam")

    def run(self, work, s):
        dt, n = s["dt"], s["n"]
        _, cpu0 = self._case(work + ".startup", dt, n, dt)
        shutil.rmtree(work + ".startup", ignore_errors=True)
        rc, cpu = self._case(work, dt, n, unsteady.END)
        r = {"ok": rc == 0, "cpu": max(cpu - cpu0, 0.0),
             "message": "" if rc == 0 else fc.guardMessage(work, "log.pimpleFoam")}
        if r["ok"]:
            d = np.loadtxt(f"{work}/postProcessing/fiberCloud/0/orientations.dat", ndmin=2)
            r["error"] = float(np.max(np.abs(d[:, 10] - [unsteady.exact(t) for t in d[:, 0]])))
        r.update(measure="max |x_c - x_exact| [m]", strain=unsteady.END, segments=1,
                 steps=round(unsteady.END/dt)*n)
        return r
