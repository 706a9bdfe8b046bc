#!/usr/bin/python3
"""The stability map (issue 12, section 4): single fibers in analytic
simple shear across the extremes of E, eta, gdot, rp and segments per
fiber, at the recommended deltaT and 10x (and 1e-3x) it, with the guard on.
Every run must be "accurate" or "ran" or "stopped" (a FatalError with the
guard's message and a non-zero exit); "wrong" (exit 0 with a non-finite
value in any written field, an error beyond the derived bound, or a crash
without a message) is a failure.

    stabilityMap.py [--corners] [--out DIR] [--work DIR]

--corners runs the 16 extreme corners only (tests/cases/stabilityCorners)
and exits non-zero if one is wrong.

Scaling. Without inertia the fiber's motion in gamma-dot*t depends on E,
eta and gdot only through S = E/(eta gdot) (with rp and the segments): the
map sweeps S over 1e-3 .. 1e16 (the span of the issue's E 1e6..1e11 Pa,
eta 1e-3..1e5 Pa s, gdot 1e-2..1e4 1/s), at gdot = 1 1/s and eta = 1000 Pa
s, and checks the scaling on its corners with the real extremes of eta and
gdot: the same S at eta 1e-3, gdot 1e4 and eta 1e5, gdot 1e-2 gives the
same orientation record in gdot*t to 1e-9 (scalingCheck).

Set-up: one fiber, d 1e-4 m, L = rp d, in the shear plane at 45 degrees
to the flow (where it turns fastest), beadChain, AB2, implicit linearHinge
bending, no contacts, to strain 5. The recommended deltaT is gdot dt =
0.01 (trade study: 3.4e-4 rad per Jeffery period at rp 20), the guard's
start-up limits permitting.

Accuracy bound, for rigid fibers (one segment, or eta gdot below 1/10 of
the Forgacs-Mason value E (ln(2 rp) - 1.75)/(2 rp^4)): the exact Jeffery angle phi(t)
(beadChain re = sqrt((N_b^2 + 1)/2)); AB2's global error with an Euler
first step is e(t) = (5/12) h^2 int |phi'''| dt + (h^2/2) |phi''(0)| + O(h^3)
(h = deltaT); the bound is twice that (the O(h^3) rest is below the
leading term for gdot h <= 0.1, where |phi'''| h/|phi''| < 1), plus 1e-6
rad for the 12 printed digits and the fiber's own flexibility."""
import argparse
import csv
import math
import os
import re
import shutil
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import foamCase as fc  # noqa: E402

D = 1e-4
STRAIN = 5.0
S_VALUES = (1e-3, 1.0, 1e3, 1e6, 1e9, 1e12, 1e16)
RP_VALUES = (5, 20, 100, 300)
SEG_VALUES = (1, 4, 16, 64)
DT_FACTORS = (1.0, 10.0)


def forgacsMason(rp):
    """(eta gdot)_crit / E"""
    return (math.log(2*rp) - 1.75)/(2*rp**4)


def jefferyPhi(t, re, phi0):
    """The exact in-plane Jeffery angle phi(t) (gdot 1) from phi0: the
    projection of exp(B t) p0 (foamCase.jefferyExact), unwrapped from phi0"""
    p0 = np.array([math.cos(phi0), math.sin(phi0), 0.0])
    p = fc.jefferyExact(p0, [[0, 1, 0], [0, 0, 0], [0, 0, 0]], fc.shapeFactor(re), t)
    ph = np.unwrap(np.concatenate(([phi0], np.arctan2(p[:, 1], p[:, 0]))))
    return ph[1:]


def ab2Bound(re, phi0, h, strain):
    """2 ((5/12) h^2 int |phi3| dt + (h^2/2) |phi2(0)|) + 1e-6 rad, with
    phi2, phi3 the 2nd and 3rd time derivatives of phi from dphi/dt = f(phi)
    = -(re^2 sin^2 phi + cos^2 phi)/(re^2 + 1): phi2 = f' f,
    phi3 = (f'' f + f'^2) f"""
    t = np.linspace(0, strain, 20001)
    ph = jefferyPhi(t, re, phi0)
    k = 1/(re*re + 1)
    f = -k*(re*re*np.sin(ph)**2 + np.cos(ph)**2)
    fp = -k*(re*re - 1)*np.sin(2*ph)
    fpp = -2*k*(re*re - 1)*np.cos(2*ph)
    p2, p3 = fp*f, (fpp*f + fp*fp)*f
    integral = float(np.trapz(np.abs(p3), t))
    return 2*((5/12)*h*h*integral + 0.5*h*h*abs(p2[0])) + 1e-6


def finiteFields(case):
    """False if any written lagrangian or field file holds nan or inf"""
    bad = re.compile(r"(?<![A-Za-z])(nan|inf)(?![A-Za-z])", re.I)
    for root, _, files in os.walk(case):
        if "postProcessing" in root or "constant" in root or "system" in root:
            continue
        for f in files:
            if f.startswith("log."):
                continue
            try:
                if bad.search(open(os.path.join(root, f), errors="replace").read()):
                    return False
            except OSError:
                pass
    return True


def runCase(work, S, rp, nSeg, dtFactor, eta=1000.0, gdot=1.0, strain=STRAIN, guardStop=True):
    L = rp*D
    E = S*eta*gdot
    dt = dtFactor*0.01/gdot
    phi0 = math.pi/4
    chain = fc.straightChain((0, 0, 0), (math.cos(phi0), math.sin(phi0), 0), L, nSeg)
    h = 0.6*L

    def write(case):
        fc.boxMesh(case, (-h, -h, -h), (h, h, h), (3, 3, 3))
        fc.seedDict(case, D)
        fc.fibersCsv(case, [chain])
        fc.properties(case, {
            "material": {"rho": 1000.0, "E": float(E), "sigmaU": 1e30},
            "hydrodynamics": {"model": "beadChain"},
            "flowProvider": {"model": "analytic",
                             "analyticCoeffs": {"flow": "simpleShear", "shearRate": float(gdot),
                                                "nu": eta/1000.0}},
            "integrator": {"model": "adamsBashforth2"},
            "bending": {"model": "linearHinge", "linearHingeCoeffs": {"implicit": True}},
            "logInterval": 100000,
            "guard": {"stop": guardStop},
            "orientationInterval": max(1, round(0.05/(gdot*dt)))})
    r = fc.Run(work, dt, strain/gdot, write)
    r._prepare(work, strain/gdot)
    rc, _ = fc.cpuRun(["fiberFoam"], work, "log.fiberFoam")
    log = open(f"{work}/log.fiberFoam", errors="replace").read()
    out = {"S": S, "rp": rp, "segments": nSeg, "dtFactor": dtFactor, "eta": eta, "gdot": gdot,
           "E": E, "bendingNumber": S*forgacsMason(rp), "error": "", "bound": "",
           "hingeRateRatio": ""}
    m = re.search(r"fastest hinge rate \S+ 1/s, (\S+) times the shear rate", log)
    if m:
        out["hingeRateRatio"] = float(m.group(1))
    finite = finiteFields(work)
    if rc != 0:
        m = re.search(r"FOAM FATAL (?:IO )?ERROR.*?\n\s*\n?(.*?)\n", log, re.S)
        out["status"] = "stopped" if m and finite else "wrong"
        out["message"] = (m.group(1).strip() if m else f"exit {rc} without a FatalError")[:600]
        return out
    if not finite:
        out.update(status="wrong", message="a written field holds nan or inf")
        return out
    out["message"] = ""
    rigid = nSeg == 1 or 1/(S*forgacsMason(rp)) < 0.1      # eta gdot < FM/10
    if not rigid:
        out["status"] = "ran"
        return out
    rec = fc.readOrientations(work)[0]
    t, e = rec[0]*gdot, rec[1]
    nb = max(1, round(rp))
    re_ = math.sqrt((nb*nb + 1)/2)
    phi = np.unwrap(np.arctan2(e[:, 1], e[:, 0]))
    phi += 2*math.pi*round((phi0 - phi[0])/(2*math.pi))
    err = float(np.max(np.abs(phi - jefferyPhi(t, re_, phi0))))
    bound = ab2Bound(re_, phi0, gdot*dt, strain)
    out.update(error=err, bound=bound, status="accurate" if err <= bound else "wrong",
               message="" if err <= bound else "Jeffery error beyond the AB2 bound")
    return out


# Dense packings (issue 12, section 4: 16 % random 3-D where phi rp <= 4,
# 35 % as planar bundles): the cells of tests/cases/denseContact at small
# size, with E = S eta gdot; contacts excludedVolume (defaults, implicit
# treatment), Coulomb mu 0.5, wallPlanes, x cyclic; to strain 1. No closed
# form: a run that ends is checked by that test's check.py (no pair or wall
# overlap beyond the bound derived there, segments and length conserved,
# contacts reached, no guard violation in the log): "ran" if it passes,
# "wrong" if not.
DENSE_GDOT, DENSE_ETA = 0.5, 12.2
DENSE_S = (1e-3, 1e6, 1e16)
DENSE_DT_FACTORS = (1.0, 2.0, 10.0)     # gdot dt 0.01, 0.02 (shearCell's stable limit), 0.1
DENSE = {   # mode: fraction, d [m], rp values, segment values, fibers (0: enough
    # that the cell's sides in y and z hold a fiber, 6 phi rp^2/pi, at least 40)
    "random16": (0.16, 0.4e-3, (5, 20), (1, 4), 0),
    "planar35": (0.35, 0.5e-3, (25,), (1, 8), 120),   # tests/cases/denseContact's bundles
}
TESTS = os.path.join(here, "..", "..", "tests", "cases")


def denseCase(work, mode, S, rp, nSeg, dtFactor, guardStop=True, strain=1.0):
    sys.path.insert(0, os.path.join(TESTS, "fiberCases"))
    from fiberCases import makeCase, write
    phi, d, _, _, n = DENSE[mode]
    n = n or max(40, math.ceil(6*phi*rp*rp/math.pi))
    L = rp*d
    E = S*DENSE_ETA*DENSE_GDOT
    v = n*math.pi*(d/2)**2*L/phi
    if mode == "random16":
        lx = max(1.5*max(L, (v/1.5)**(1/3)), 3*L)   # the cell list: lx > 2 (l + range)
        ly = lz = math.sqrt(v/lx)
        orient = ("orientation { type random3D; }\npacking grow;\n"
                  "growCoeffs { maxSweeps 40000; logEvery 1000; startScale 0.6;"
                  " maxGrowth 0.005; }\n")
    else:
        lz = 8*d
        lx = max(math.sqrt(v/lz), 2.6*L)
        ly = v/(lx*lz)
        orient = "orientation { type aligned; direction (1 0 0); }\npacking lattice;\n"
    cloud = (f"material {{ rho 1000; E {E!r}; sigmaU 1e30; }}\n"
             "hydrodynamics { model beadChain; }\n"
             f"flowProvider {{ model analytic; analyticCoeffs {{ flow simpleShear;"
             f" shearRate {DENSE_GDOT!r}; nu {DENSE_ETA/1000!r}; }} }}\n"
             "integrator { model adamsBashforth2; }\n"
             "bending { model linearHinge; linearHingeCoeffs { implicit true; } }\n"
             f"contact {{ model excludedVolume; excludedVolumeCoeffs {{"
             f" shearRateRef {DENSE_GDOT!r}; treatment implicit; }} }}\n"
             "friction { model coulomb; coulombCoeffs { mu 0.5; } }\n"
             "wall { model wallPlanes; }\nbreakage { model none; }\n"
             f"guard {{ stop {'true' if guardStop else 'false'}; }}\n")
    dt = dtFactor*0.01/DENSE_GDOT
    shutil.rmtree(work, ignore_errors=True)
    makeCase(work, (0, -ly/2, -lz/2), (lx, ly/2, lz/2),
             (max(2, int(lx/2e-3)), max(2, int(ly/2e-3)), max(1, int(lz/2e-3))),
             {"left": ("cyclic; neighbourPatch right", ["xmin"]),
              "right": ("cyclic; neighbourPatch left", ["xmax"]),
              "walls": ("wall", ["ymin", "ymax", "zmin", "zmax"])},
             [], d, cloud, endTime=strain/DENSE_GDOT, deltaT=dt,
             writeInterval=max(1, round(0.25/(dtFactor*0.01))), logInterval=100000)
    m = 1.05*d/2
    write(f"{work}/system/fiberSeedDict", "system", "fiberSeedDict", f"""
cloud fiberCloud;
method box;
boxCoeffs {{ min ({m!r} {-ly/2 + m!r} {-lz/2 + m!r}); max ({lx - m!r} {ly/2 - m!r} {lz/2 - m!r}); }}
count {n};
length {{ distribution fixed; value {L!r}; }}
diameter {{ distribution fixed; value {d!r}; }}
nSegments {nSeg};
{orient}seed 5;
""")
    with open(f"{work}/params", "w") as f:
        f.write(f"{L!r} {d!r} {nSeg} {n} {lx!r} {ly!r} {lz!r}\n")
    out = {"S": S, "rp": rp, "segments": nSeg, "dtFactor": dtFactor, "eta": DENSE_ETA,
           "gdot": DENSE_GDOT, "E": E, "bendingNumber": S*forgacsMason(rp), "error": "",
           "bound": "", "hingeRateRatio": "", "fraction": mode,
           "guard": "on" if guardStop else "off"}
    for app in ("blockMesh", "fiberSeed"):
        rc, _ = fc.cpuRun([app], work, f"log.{app}")
        if rc != 0:
            out.update(status="setup failed", message=f"{app} failed")
            return out
    rc, _ = fc.cpuRun(["fiberFoam"], work, "log.fiberFoam")
    log = open(f"{work}/log.fiberFoam", errors="replace").read()
    finite = finiteFields(work)
    if rc != 0:
        m = re.search(r"FOAM FATAL (?:IO )?ERROR.*?\n\s*\n?(.*?)\n", log, re.S)
        out["status"] = "stopped" if m and finite else "wrong"
        out["message"] = (m.group(1).strip() if m else f"exit {rc} without a FatalError")[:600]
        return out
    if not finite:
        out.update(status="wrong", message="a written field holds nan or inf")
        return out
    import subprocess
    chk = subprocess.run(["/usr/bin/python3", os.path.join(TESTS, "denseContact", "check.py"),
                          work, os.path.join(TESTS, "fiberCases")],
                         capture_output=True, text=True)
    text = (chk.stdout + chk.stderr).strip().splitlines()
    if chk.returncode == 0:
        out.update(status="ran", message="")
    else:
        out.update(status="wrong",
                   message="; ".join(x for x in text if x.startswith("FAILED"))[:600])
    return out


def denseCases():
    """The dense part of the map: (mode, S, rp, segments, deltaT factor)"""
    return [(mode, S, rp, n, f) for mode, (_, _, rps, segs, _) in DENSE.items()
            for f in DENSE_DT_FACTORS for S in DENSE_S for rp in rps for n in segs]


# Dense corners for the case test (tests/cases/stabilityDenseCorners): the
# fastest step that runs, a start-up stop, a stop during the run on the
# overlap bound, and the planar bundles at twice the recommended step
DENSE_CORNERS = (("random16", 1e-3, 5, 4, 10.0), ("random16", 1e16, 20, 4, 1.0),
                 ("random16", 1e6, 20, 1, 2.0), ("planar35", 1e-3, 25, 8, 2.0))


def corners():
    """The 16 extreme corners: S, rp, segments (l/d >= 1), deltaT factor"""
    out = []
    for S in (S_VALUES[0], S_VALUES[-1]):
        for rp in (RP_VALUES[0], RP_VALUES[-1]):
            for nSeg in (1, min(SEG_VALUES[-1], rp)):
                for f in DT_FACTORS:
                    out.append((S, rp, nSeg, f))
    return out


def scalingCheck(work):
    """Same S at the extreme (eta, gdot) pairs: the same record in gdot t"""
    recs = []
    for eta, gdot in ((1e-3, 1e4), (1e5, 1e-2)):
        d = f"{work}/scaling-{eta:g}-{gdot:g}"
        r = runCase(d, 1e6, 20, 4, 1.0, eta=eta, gdot=gdot)
        if r["status"] not in ("accurate", "ran"):
            return False, f"eta {eta:g}, gdot {gdot:g}: {r['status']} {r['message']}"
        t, e, _ = fc.readOrientations(d)[0]
        recs.append((t*gdot, e))
    (t0, e0), (t1, e1) = recs
    if len(t0) != len(t1) or np.max(np.abs(t0 - t1)) > 1e-9:
        return False, "the write times in gdot t differ"
    diff = float(np.max(np.abs(e0 - e1)))
    return diff < 1e-9, f"max |e(eta 1e-3, gdot 1e4) - e(eta 1e5, gdot 1e-2)| = {diff:.2e}"


def plot(rows, out):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    colours = {"accurate": "tab:green", "ran": "tab:olive", "stopped": "tab:orange",
               "wrong": "tab:red"}
    fig, axes = plt.subplots(1, len(DT_FACTORS), figsize=(6*len(DT_FACTORS), 4.5), squeeze=False)
    single = [r for r in rows if str(r.get("fraction", "0")) in ("0", "")]
    dense = [r for r in rows if str(r.get("fraction", "0")) not in ("0", "")]
    for ax, f in zip(axes[0], DT_FACTORS):
        for r in single:
            if float(r["dtFactor"]) != f:
                continue
            x = math.log10(float(r["S"]))
            y = RP_VALUES.index(int(r["rp"])) + 0.18*(SEG_VALUES.index(int(r["segments"])) - 1.5)
            ax.scatter(x, y, c=colours[r["status"]], s=40, marker="s")
        ax.set_yticks(range(len(RP_VALUES)), [f"rp {rp}" for rp in RP_VALUES])
        ax.set_xlabel("log10 E/(eta gdot)   (rows: segments 1, 4, 16, 64 bottom to top)")
        ax.set_title(f"gdot dt = {0.01*f:g} ({f:g} x recommended)")
        for k, c in colours.items():
            ax.scatter([], [], c=c, marker="s", label=k)
        ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "stabilityMap.png"), dpi=110)
    plt.close(fig)
    if dense:
        plotDense(dense, out, plt, colours)


def plotDense(rows, out, plt, colours):
    """The dense part: rows (fraction, rp, segments), x log10 S; a run with
    the guard off is the hollow marker beside its guarded one"""
    lines = [(mode, rp, n) for mode, (_, _, rps, segs, _) in DENSE.items()
             for rp in rps for n in segs]
    fig, axes = plt.subplots(1, len(DENSE_DT_FACTORS), figsize=(5.5*len(DENSE_DT_FACTORS), 3.6),
                             squeeze=False)
    for ax, f in zip(axes[0], DENSE_DT_FACTORS):
        for r in rows:
            if float(r["dtFactor"]) != f:
                continue
            y = lines.index((r["fraction"], int(r["rp"]), int(r["segments"])))
            st = r["status"].split(" ")[0]
            off = r.get("guard") == "off"
            ax.scatter(math.log10(float(r["S"])) + (0.35 if off else 0), y,
                       s=60, marker="s", c="none" if off else colours.get(st, "k"),
                       edgecolors=colours.get(st, "k"))
        ax.set_yticks(range(len(lines)), [f"{m[:-2]} {m[-2:]} %, rp {rp}, {n} seg"
                                          for m, rp, n in lines], fontsize=8)
        ax.set_xlabel("log10 E/(eta gdot)   (hollow, right: the same with the guard off)")
        ax.set_title(f"dense, gdot dt = {0.01*f:g} ({f:g} x recommended), strain 1")
        for k, c in colours.items():
            ax.scatter([], [], c=c, marker="s", label=k)
        ax.legend(fontsize=7, loc="center right")
        ax.set_xlim(-4.5, 23)       # the legend right of S = 1e16
        ax.set_ylim(-0.6, len(lines) - 0.4)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "stabilityMapDense.png"), dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--corners", action="store_true")
    ap.add_argument("--denseCorners", action="store_true",
                    help="the 4 dense corners only (tests/cases/stabilityDenseCorners)")
    ap.add_argument("--dense", action="store_true",
                    help="only the dense part (16 %% random, 35 %% planar), the single-fiber "
                         "rows kept from OUT/stabilityMap.csv")
    ap.add_argument("--out", default=os.path.join(os.environ.get("FIBERFOAM_DIR", "."),
                                                  "docs", "tradeStudy"))
    ap.add_argument("--work", default=os.path.join(os.environ.get("FIBERFOAM_DIR", "."),
                                                   "platforms", "stabilityMap"))
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    if a.denseCorners:
        bad = 0
        for k, c in enumerate(DENSE_CORNERS):
            r = denseCase(os.path.join(a.work, f"denseCorner{k}"), *c)
            bad += r["status"] not in ("ran", "stopped")
            print(f"{c[0]} S {c[1]:8.0e} rp {c[2]:3d} segments {c[3]:2d} dt x{c[4]:<6g}: "
                  f"{r['status']:>8}" + (f"  ({r['message']})" if r["message"] else ""),
                  flush=True)
        sys.exit(1 if bad else 0)
    if a.corners:
        cases = corners()
    elif a.dense:
        cases = []
    else:
        cases = [(S, rp, n, f) for f in DT_FACTORS for S in S_VALUES for rp in RP_VALUES
                 for n in SEG_VALUES if rp/n >= 1]
        cases += [(S, 20, 4, 1e-3) for S in (S_VALUES[0], S_VALUES[-1])]
    rows = []
    for k, (S, rp, n, f) in enumerate(cases):
        strain = 0.05 if f < 1 else STRAIN      # 1e-3 x: 5000 steps
        d = os.path.join(a.work, f"case{k}")
        r = runCase(d, S, rp, n, f, strain=strain)
        rows.append(r)
        print(f"S {S:8.0e} rp {rp:3d} segments {n:2d} dt x{f:<6g}: {r['status']:>8}"
              + (f"  error {r['error']:.2e} <= {r['bound']:.2e}" if r["error"] != "" else "")
              + (f"  ({r['message']})" if r["message"] else ""), flush=True)
        if r["status"] != "wrong":
            shutil.rmtree(d, ignore_errors=True)
    if not a.corners:
        for k, (mode, S, rp, n, f) in enumerate(denseCases()):
            d = os.path.join(a.work, f"dense{k}")
            r = denseCase(d, mode, S, rp, n, f)
            rows.append(r)
            print(f"{mode} S {S:8.0e} rp {rp:3d} segments {n:2d} dt x{f:<6g}: "
                  f"{r['status']:>8}" + (f"  ({r['message']})" if r["message"] else ""),
                  flush=True)
            if r["status"] == "stopped" and "step from time" in r["message"] \
                    and sum(x.get("guard") == "off" for x in rows) < 4:
                # what the guard prevents (a stop during the run, not at the
                # start): the same case with the guard warning only
                g = denseCase(d + "-guardOff", mode, S, rp, n, f, guardStop=False)
                g["status"] = {"ran": "ran (guard off)"}.get(g["status"], g["status"] + " (guard off)")
                rows.append(g)
                print(f"   the same, guard off: {g['status']}"
                      + (f"  ({g['message']})" if g["message"] else ""), flush=True)
                shutil.rmtree(d + "-guardOff", ignore_errors=True)
            if r["status"] != "wrong":
                shutil.rmtree(d, ignore_errors=True)
    ok, msg = (True, "not run (--dense)") if a.dense else scalingCheck(a.work)
    print(f"scaling check (same S = 1e6 at eta 1e-3, gdot 1e4 and eta 1e5, gdot 1e-2): "
          f"{'passed' if ok else 'FAILED'}: {msg}")
    nWrong = sum(r["status"] == "wrong" for r in rows)    # guard off: not counted
    if not a.corners:
        os.makedirs(a.out, exist_ok=True)
        fields = ["fraction", "guard", "S", "rp", "segments", "dtFactor", "eta", "gdot", "E",
                  "bendingNumber", "hingeRateRatio", "status", "error", "bound", "message"]
        old = os.path.join(a.out, "stabilityMap.csv")
        if a.dense and os.path.isfile(old):
            rows = [r for r in csv.DictReader(open(old))
                    if r.get("fraction", "0") in ("0", "", None)] + rows
        for r in rows:
            if r.get("fraction") in (None, ""):
                r["fraction"] = "0"
            r.setdefault("guard", "on")
        with open(os.path.join(a.out, "stabilityMap.csv"), "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=fields)
            w.writeheader()
            w.writerows(rows)
        plot(rows, a.out)
        print(f"stabilityMap: wrote {a.out}/stabilityMap.csv and stabilityMap.png")
    counts = {s: sum(r["status"] == s and r.get("guard", "on") == "on" for r in rows)
              for s in ("accurate", "ran", "stopped", "wrong")}
    print("stabilityMap: " + ", ".join(f"{v} {k}" for k, v in counts.items()))
    sys.exit(1 if nWrong or not ok else 0)


if __name__ == "__main__":
    main()
