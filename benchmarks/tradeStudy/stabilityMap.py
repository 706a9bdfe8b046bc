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
    for ax, f in zip(axes[0], DT_FACTORS):
        for r in rows:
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


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--corners", action="store_true")
    ap.add_argument("--out", default=os.path.join(os.environ.get("FIBERFOAM_DIR", "."),
                                                  "docs", "tradeStudy"))
    ap.add_argument("--work", default=os.path.join(os.environ.get("FIBERFOAM_DIR", "."),
                                                   "platforms", "stabilityMap"))
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    if a.corners:
        cases = corners()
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
    ok, msg = scalingCheck(a.work)
    print(f"scaling check (same S = 1e6 at eta 1e-3, gdot 1e4 and eta 1e5, gdot 1e-2): "
          f"{'passed' if ok else 'FAILED'}: {msg}")
    nWrong = sum(r["status"] == "wrong" for r in rows)
    if not a.corners:
        os.makedirs(a.out, exist_ok=True)
        fields = ["S", "rp", "segments", "dtFactor", "eta", "gdot", "E", "bendingNumber",
                  "hingeRateRatio", "status", "error", "bound", "message"]
        with open(os.path.join(a.out, "stabilityMap.csv"), "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=fields)
            w.writeheader()
            w.writerows(rows)
        plot(rows, a.out)
        print(f"stabilityMap: wrote {a.out}/stabilityMap.csv and stabilityMap.png")
    counts = {s: sum(r["status"] == s for r in rows) for s in ("accurate", "ran", "stopped", "wrong")}
    print("stabilityMap: " + ", ".join(f"{v} {k}" for k, v in counts.items()))
    sys.exit(1 if nWrong or not ok else 0)


if __name__ == "__main__":
    main()
