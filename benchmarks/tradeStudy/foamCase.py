"""Case writing and running for the trade study (bin/fiberTradeStudy).

A scene run is a fiber case written from scratch: a blockMesh box, the
fibers as a fiberSeed CSV of hinge coordinates, fiberCloudProperties from a
settings dict, then fiberSeed and fiberFoam. The CPU time of fiberFoam is
its own user + system time (os.wait4), less that of the same case run for
one step (the start-up: mesh, flow, seeding), so that the cost is the cost
of the time loop."""
import math
import os
import re
import shutil
import subprocess

import numpy as np


def header(cls, loc, obj):
    return ("FoamFile\n{\n    version 2.0;\n    format ascii;\n"
            f"    class {cls};\n    location \"{loc}\";\n    object {obj};\n}}\n")


FV_SCHEMES = header("dictionary", "system", "fvSchemes") + """
ddtSchemes { default steadyState; }
gradSchemes { default Gauss linear; }
divSchemes { default none; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
"""

FV_SOLUTION = header("dictionary", "system", "fvSolution") + "\nsolvers {}\n"


def boxMesh(case, lo, hi, cells, empty=False):
    """blockMeshDict of the box lo..hi, all faces one wall patch (or the
    z faces empty: the planar mode)"""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    v = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
         (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
    sides = "(0 4 7 3) (2 6 5 1) (1 5 4 0) (3 7 6 2)"
    if empty:
        patches = (f"    walls {{ type wall; faces ({sides}); }}\n"
                   "    frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); }\n")
    else:
        patches = f"    walls {{ type wall; faces ({sides} (0 3 2 1) (4 5 6 7)); }}\n"
    os.makedirs(f"{case}/system", exist_ok=True)
    with open(f"{case}/system/blockMeshDict", "w") as f:
        f.write(header("dictionary", "system", "blockMeshDict"))
        f.write("scale 1;\nvertices (" + " ".join(f"({a!r} {b!r} {c!r})" for a, b, c in v)
                + ");\n")
        f.write(f"blocks (hex (0 1 2 3 4 5 6 7) ({cells[0]} {cells[1]} {cells[2]}) "
                "simpleGrading (1 1 1));\nedges ();\n")
        f.write("boundary\n(\n" + patches + ");\nmergePatchPairs ();\n")


def controlDict(case, deltaT, endTime, adaptive=None):
    """Fixed deltaT, written at the end; or, with adaptive = {'maxDeltaT':
    s}, fiberFoam's adjustTimeStep from deltaT on, written at the end
    (adjustableRunTime: the last step lands on endTime). An adaptive run
    records its orientations every step and the scenes interpolate them to
    the reference's record times (atTimes), so that it writes no more than
    a fixed run does"""
    if adaptive:
        write = (f"writeControl adjustableRunTime; writeInterval {endTime!r};\n"
                 f"adjustTimeStep yes; maxDeltaT {adaptive['maxDeltaT']!r};\n")
    else:
        write = f"writeControl timeStep; writeInterval {max(1, round(endTime/deltaT))};\n"
    with open(f"{case}/system/controlDict", "w") as f:
        f.write(header("dictionary", "system", "controlDict"))
        f.write(f"""
application fiberFoam; startFrom startTime; startTime 0; stopAt endTime;
endTime {endTime!r}; deltaT {deltaT!r};
{write}purgeWrite 0; writeFormat ascii; writePrecision 17; writeCompression off;
timeFormat general; timePrecision 12; runTimeModifiable false;
""")


def seedDict(case, diameter):
    with open(f"{case}/system/fiberSeedDict", "w") as f:
        f.write(header("dictionary", "system", "fiberSeedDict"))
        f.write(f"\ncloud fiberCloud;\nmethod csv;\n"
                f"csvCoeffs {{ file \"<constant>/fibers.csv\"; diameter {diameter!r}; }}\n")


def fibersCsv(case, chains):
    """chains: list of (nHinges x 3) arrays of hinge positions"""
    os.makedirs(f"{case}/constant", exist_ok=True)
    with open(f"{case}/constant/fibers.csv", "w") as f:
        f.write("fiberId,x,y,z\n")
        for i, h in enumerate(chains):
            for p in h:
                f.write(f"{i},{p[0]!r},{p[1]!r},{p[2]!r}\n")


def straightChain(centre, direction, length, nSegments):
    p = np.asarray(direction, float)
    p = p/np.linalg.norm(p)
    s = np.linspace(-length/2, length/2, nSegments + 1)
    return np.asarray(centre, float) + np.outer(s, p)


def dictText(d, indent=0):
    """A nested python dict as an OpenFOAM dictionary body"""
    pad = " "*indent
    out = []
    for k, v in d.items():
        if isinstance(v, dict):
            out.append(f"{pad}{k}\n{pad}{{\n{dictText(v, indent + 4)}{pad}}}\n")
        elif isinstance(v, bool):
            out.append(f"{pad}{k} {'true' if v else 'false'};\n")
        elif isinstance(v, float):
            out.append(f"{pad}{k} {v!r};\n")
        else:
            out.append(f"{pad}{k} {v};\n")
    return "".join(out)


def properties(case, d):
    os.makedirs(f"{case}/constant", exist_ok=True)
    with open(f"{case}/constant/fiberCloudProperties", "w") as f:
        f.write(header("dictionary", "constant", "fiberCloudProperties") + "\n" + dictText(d))


def cpuRun(args, cwd, log):
    """Runs args in cwd, output to log; (returncode, CPU seconds)"""
    with open(f"{cwd}/{log}", "w") as out:
        p = subprocess.Popen(args, cwd=cwd, stdout=out, stderr=subprocess.STDOUT)
        _, status, usage = os.wait4(p.pid, 0)
    return os.waitstatus_to_exitcode(status), usage.ru_utime + usage.ru_stime


def guardMessage(case, log="log.fiberFoam"):
    """The first FOAM FATAL message line of a stopped run, shortened"""
    try:
        text = open(f"{case}/{log}").read()
    except OSError:
        return "no log"
    m = re.search(r"FOAM FATAL (?:IO )?ERROR.*?\n\s*\n?(.*?)\n", text, re.S)
    return (m.group(1).strip() if m else "exit code != 0")[:160]


class Run:
    """One fiber run: write(case) fills the case, then run() meshes, seeds
    and steps it, measuring the loop CPU against a one-step run"""

    def __init__(self, case, deltaT, endTime, write, adaptive=None):
        self.case, self.deltaT, self.endTime, self.write = case, deltaT, endTime, write
        self.adaptive = adaptive

    def _prepare(self, case, endTime):
        shutil.rmtree(case, ignore_errors=True)
        os.makedirs(case)
        self.write(case)
        with open(f"{case}/system/fvSchemes", "w") as f:
            f.write(FV_SCHEMES)
        with open(f"{case}/system/fvSolution", "w") as f:
            f.write(FV_SOLUTION)
        controlDict(case, self.deltaT, endTime,
                    self.adaptive if endTime > self.deltaT else None)
        for app in ("blockMesh", "fiberSeed"):
            rc, _ = cpuRun([app], case, f"log.{app}")
            if rc != 0:
                raise RuntimeError(f"{case}: {app} failed (log.{app})")

    def run(self):
        """{'ok', 'cpu', 'message'}: cpu of the time loop [s]"""
        start = self.case + ".startup"
        self._prepare(start, self.deltaT)
        _, cpu0 = cpuRun(["fiberFoam"], start, "log.fiberFoam")
        shutil.rmtree(start, ignore_errors=True)
        self._prepare(self.case, self.endTime)
        rc, cpu = cpuRun(["fiberFoam"], self.case, "log.fiberFoam")
        ok = rc == 0
        if ok and self.adaptive:
            # The per-step orientation records an adaptive run needs for the
            # comparison are not its cost: time the same (deterministic) run
            # again without them
            timing = self.case + ".timing"
            self._prepare(timing, self.endTime)
            p = f"{timing}/constant/fiberCloudProperties"
            text = re.sub(r"(?m)^(\s*orientationInterval\s+)\d+;", r"\g<1>0;", open(p).read())
            open(p, "w").write(text)
            rc2, cpu2 = cpuRun(["fiberFoam"], timing, "log.fiberFoam")
            if rc2 == 0 and countSteps(timing) == countSteps(self.case):
                cpu = cpu2
            shutil.rmtree(timing, ignore_errors=True)
        return {"ok": ok, "cpu": max(cpu - cpu0, 0.0), "nSteps": countSteps(self.case),
                "message": "" if ok else guardMessage(self.case)}


def countSteps(case, log="log.fiberFoam"):
    """The time steps an adaptive fiberFoam run took (its "deltaT = " lines,
    one per step after the first); None for a fixed step (no such lines)"""
    try:
        text = open(f"{case}/{log}").read()
    except OSError:
        return None
    n = len(re.findall(r"^deltaT = ", text, re.M))
    return n + 1 if n else None


def atTimes(t, y, times, tol=1e-9):
    """y (rows at the times t, increasing) at each of times: the row itself
    where t holds that time (to tol relative), else the cubic Lagrange
    interpolant of the 4 nearest rows (error O(h^4): below 1e-8 of y's
    scale for the per-step records of an adaptive run); None if a time is
    outside t"""
    t = np.asarray(t, float)
    y = np.asarray(y, float)
    scale = tol*max(abs(t).max(), 1.0)
    out = []
    for tj in times:
        if tj < t[0] - scale or tj > t[-1] + scale:
            return None
        k = int(np.argmin(abs(t - tj)))
        if abs(t[k] - tj) <= scale:
            out.append(y[k])
            continue
        i0 = min(max(int(np.searchsorted(t, tj)) - 2, 0), len(t) - 4)
        ts = t[i0:i0 + 4]
        v = np.zeros_like(y[0])
        for a in range(4):
            w = np.prod([(tj - ts[b])/(ts[a] - ts[b]) for b in range(4) if b != a])
            v = v + w*y[i0 + a]
        out.append(v)
    return np.array(out)



def readOrientations(case):
    """{fiberId: (t, e (n x 3), maxHingeAngle)} from orientations.dat"""
    data = np.loadtxt(f"{case}/postProcessing/fiberCloud/0/orientations.dat", comments="#",
                      ndmin=2)
    out = {}
    for i in np.unique(data[:, 1]).astype(int):
        rows = data[data[:, 1] == i]
        out[i] = (rows[:, 0], rows[:, 3:6], rows[:, 9])
    return out


def jefferyExact(p0, gradU, lam, t):
    """Exact Jeffery orientation p(t) in a constant linear flow: p(t) =
    exp(B t) p0/|exp(B t) p0|, B = W + lam D (Jeffery's equation dp/dt =
    B p - (p.B p) p is the projection of the linear ODE q' = B q)"""
    L = np.asarray(gradU, float)
    B = 0.5*(L - L.T) + lam*0.5*(L + L.T)
    w, V = np.linalg.eig(B)
    Vi = np.linalg.inv(V)
    out = []
    for tk in np.atleast_1d(t):
        q = (V @ np.diag(np.exp(w*tk)) @ Vi @ p0).real
        out.append(q/np.linalg.norm(q))
    return np.array(out)


def shapeFactor(re):
    return (re*re - 1)/(re*re + 1)


def beadChainRe(nBeads):
    """A straight chain of N touching beads: re = sqrt((N^2 + 1)/2)"""
    return math.sqrt((nBeads**2 + 1)/2)


def coxRe(rp):
    """Cox (1971): re = 1.24 rp/sqrt(ln rp), the slenderBody rotation law"""
    return 1.24*rp/math.sqrt(math.log(rp))
