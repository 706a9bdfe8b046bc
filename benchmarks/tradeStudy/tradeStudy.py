#!/usr/bin/python3
"""The speed-accuracy trade study (issue 12, section 1): sweeps each
accuracy knob on reference scenes, measures the error against a reference
that does not come from the code under test, and the CPU time of the time
loop per unit strain. Run through bin/fiberTradeStudy (docs/tradeStudy.md).

    tradeStudy.py [--scenes a,b] [--quick] [--out DIR] [--work DIR]

Writes DIR/tradeStudy.csv, DIR/tradeStudy.md (the table and the observed
orders) and DIR/<scene>-<knob>.png (error against CPU time)."""
import argparse
import csv
import math
import os
import re
import sys
import time

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
sys.path.insert(0, os.path.join(here, "scenes"))
import shearScenes  # noqa: E402
import poiseuilleScene  # noqa: E402
import contactScene  # noqa: E402
import subCycleScene  # noqa: E402
import relaxScene  # noqa: E402
import gateScene  # noqa: E402
import denseScene  # noqa: E402
import snakeScene  # noqa: E402
import bucklingScene  # noqa: E402

SCENES = {s.name: s for s in (shearScenes.Jeffery(), shearScenes.Ensemble(),
                              poiseuilleScene.Poiseuille(), contactScene.Contact(),
                              subCycleScene.SubCycle(), relaxScene.Relax(), gateScene.Gate(),
                              denseScene.Dense(), snakeScene.Snake(),
                              bucklingScene.Buckling())}

FIELDS = ["scene", "knob", "value", "status", "error", "measure",
          "cpu_s_per_unit_strain", "segment_steps_per_cpu_s", "segments", "steps", "adaptive",
          "message"]


def convergenceKey(row):
    """(group, h) of a row on a convergence path, or None: deltaT rows
    ("AB2 0.01", or "0.01" for AB2 scenes), interpolation rows ("cellPoint
    N 23": h = 2/N, the channel's half-width 1 m), bending rows of a scheme
    ("AB2-explicit 0.01"), the buckling rate's segments (h = 1/N)"""
    v = row["value"].split()
    if row["knob"] == "bending" and len(v) == 2 and "-" in v[0]:
        return (v[0], float(v[1]))
    if row["knob"] == "segments" and row["scene"] == "buckling":
        return ("1/segments", 1.0/float(v[0]))
    if row["knob"] == "deltaT" and v[:2] == ["gdot", "dt"]:
        return ("AB2", float(v[2]))
    if row["knob"] == "deltaT":
        return (v[0], float(v[1])) if len(v) == 2 else ("AB2", float(v[0]))
    if row["knob"] == "interpolation" and len(v) == 3 and v[1] == "N":
        return (v[0], 2.0/float(v[2]))
    return None


def observedOrders(rows):
    """Least-squares slope of log(error) on log(h) (h: deltaT or the mesh
    spacing) per scene, knob and group, over the points with error > 0;
    a path needs 3 points"""
    paths = {}
    for r in rows:
        key = convergenceKey(r)
        if key and r["status"] == "ok" and r["error"] and r["error"] > 0:
            paths.setdefault((r["scene"], r["knob"], key[0]), []).append((key[1], r["error"]))
    out = []
    for (scene, knob, group), pts in sorted(paths.items()):
        if len(pts) < 3:
            continue
        x = np.log([h for h, _ in pts])
        y = np.log([e for _, e in pts])
        out.append((scene, f"{knob} ({group})", float(np.polyfit(x, y, 1)[0]), len(pts)))
    return out


def adaptiveSavings(rows):
    """Adaptive time stepping against the best fixed deltaT at equal error
    (issue 12, section 5): per adaptive row, the CPU and the steps a fixed
    deltaT of the same scene would need for the same error, interpolated
    log-log between the scene's fixed-deltaT rows (AB2 where a scene has
    both integrators); None beyond their range, where no equal error is
    measured. Steps are exact, CPU times are as noisy as the table's."""
    out = []
    for r in rows:
        if r.get("adaptive") != "yes" or r["status"] != "ok" or r["error"] is None:
            continue
        fixed = [f for f in rows if f["scene"] == r["scene"] and f["knob"] == "deltaT"
                 and f["status"] == "ok" and f["error"] and f["error"] > 0
                 and convergenceKey(f) and convergenceKey(f)[0] == "AB2"]
        fixed.sort(key=lambda f: f["error"])
        e = [math.log(f["error"]) for f in fixed]
        cpu, steps = None, None
        exact = [f for f in rows if f["scene"] == r["scene"] and f["knob"] == "deltaT"
                 and f["status"] == "ok" and f["error"] == 0]
        if r["error"] == 0 and exact:
            # no difference from the reference: the fewest-step fixed run that
            # has none either (the reference itself where it is a row)
            best = min(exact, key=lambda f: float(f["steps"]))
            out.append((r, best["cpu_s_per_unit_strain"], float(best["steps"])))
            continue
        if len(fixed) >= 2 and e[0] <= math.log(r["error"]) <= e[-1]:
            x = math.log(r["error"])
            cpu = math.exp(np.interp(x, e, [math.log(f["cpu_s_per_unit_strain"]) for f in fixed]))
            steps = math.exp(np.interp(x, e, [math.log(float(f["steps"])) for f in fixed]))
        out.append((r, cpu, steps))
    return out


def plots(rows, out):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import matplotlib.ticker  # noqa: F401
    except ImportError:
        print("tradeStudy: no matplotlib, no plots (bin/fiberFoam-setup installs it)")
        return []
    names = []
    for scene, knob in sorted({(r["scene"], r["knob"]) for r in rows}):
        sel = [r for r in rows if r["scene"] == scene and r["knob"] == knob]
        ok = [r for r in sel if r["status"] == "ok" and r["error"] > 0]
        fig, ax = plt.subplots(figsize=(6, 4.2))
        groups = {}
        for r in ok:
            key = convergenceKey(r)
            g = key[0] if key else knob
            groups.setdefault(g, []).append(r)
        for g, rs in groups.items():
            rs.sort(key=lambda r: r["cpu_s_per_unit_strain"])
            path = convergenceKey(rs[0]) is not None    # a line only along a refinement
            ax.loglog([max(r["cpu_s_per_unit_strain"], 1e-6) for r in rs],
                      [r["error"] for r in rs], "o-" if path else "o", label=g)
            for r in rs:
                ax.annotate(r["value"], (max(r["cpu_s_per_unit_strain"], 1e-6), r["error"]),
                            fontsize=7, xytext=(3, 3), textcoords="offset points")
        stopped = [r["value"] for r in sel if r["status"] != "ok"]
        title = f"{scene}: {knob}"
        if stopped:
            title += "\nstopped: " + ", ".join(stopped)
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("CPU s per unit strain (time loop)")
        ax.set_ylabel(sel[0]["measure"] if sel else "error")
        if len(groups) > 1:
            ax.legend(fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
        for axis in (ax.xaxis, ax.yaxis):      # short labels, also within one decade
            axis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%.3g"))
            axis.set_minor_formatter(matplotlib.ticker.FormatStrFormatter("%.3g"))
        ax.tick_params(axis="x", which="both", labelrotation=45, labelsize=7)
        ax.tick_params(axis="y", which="both", labelsize=7)
        fig.tight_layout()
        name = f"{scene}-{knob}.png"
        fig.savefig(os.path.join(out, name), dpi=110)
        plt.close(fig)
        names.append(name)
    # adaptive against fixed deltaT, error against steps (exact, no timing noise)
    for scene in sorted({r["scene"] for r in rows if r.get("adaptive") == "yes"}):
        fixed = sorted([r for r in rows if r["scene"] == scene and r["knob"] == "deltaT"
                        and r["status"] == "ok" and r["error"]], key=lambda r: float(r["steps"]))
        adapt = [r for r in rows if r["scene"] == scene and r.get("adaptive") == "yes"
                 and r["status"] == "ok" and r["error"]]
        if not fixed or not adapt:
            continue        # nothing to draw on log axes (errors 0: the gate)
        fig, ax = plt.subplots(figsize=(6, 4.2))
        ax.loglog([float(r["steps"]) for r in fixed], [r["error"] for r in fixed], "o-",
                  label="fixed deltaT")
        ax.loglog([float(r["steps"]) for r in adapt], [r["error"] for r in adapt], "s",
                  label="adjustTimeStep")
        for r in fixed + adapt:
            ax.annotate(r["value"], (float(r["steps"]), r["error"]), fontsize=7,
                        xytext=(3, 3), textcoords="offset points")
        ax.set_xlabel("time steps")
        ax.set_ylabel(adapt[0]["measure"])
        ax.set_title(f"{scene}: adaptive against fixed deltaT", fontsize=9)
        ax.legend(fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
        fig.tight_layout()
        name = f"{scene}-adaptiveSaving.png"
        fig.savefig(os.path.join(out, name), dpi=110)
        plt.close(fig)
        names.append(name)
    return names


def fmt(x, spec=".3g"):
    return "" if x is None or (isinstance(x, float) and math.isnan(x)) else format(x, spec)


def writeTables(rows, orders, out, wall, note=""):
    with open(os.path.join(out, "tradeStudy.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in FIELDS})
    with open(os.path.join(out, "tradeStudy.md"), "w") as f:
        f.write("<!-- written by bin/fiberTradeStudy: do not edit -->\n")
        f.write(f"Written by `bin/fiberTradeStudy` in {wall:.0f} s wall "
                f"({time.strftime('%Y-%m-%d')}, 2-core machine){note}.\n\n")
        f.write("| scene | knob | value | status | error | error measure | "
                "CPU s / unit strain | segment-steps / CPU s |\n|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            f.write(f"| {r['scene']} | {r['knob']} | {r['value']} | {r['status']} | "
                    f"{fmt(r.get('error'))} | {r['measure']} | "
                    f"{fmt(r.get('cpu_s_per_unit_strain'))} | "
                    f"{fmt(r.get('segment_steps_per_cpu_s'))} |\n")
        if orders:
            f.write("\nObserved order of convergence (least-squares slope of log error "
                    "on log deltaT, or on log h of the flow mesh):\n\n"
                    "| scene | path | order | points |\n|---|---|---|---|\n")
            for scene, tag, slope, n in orders:
                f.write(f"| {scene} | {tag} | {slope:.2f} | {n} |\n")
        savings = adaptiveSavings(rows)
        if savings:
            f.write("\nAdaptive time stepping (adjustTimeStep) against a fixed deltaT at "
                    "equal error (log-log interpolation between the scene's fixed-deltaT "
                    "rows; blank: the adaptive error is outside their range):\n\n"
                    "| scene | adaptive run | error | steps | CPU s / unit strain | "
                    "fixed deltaT: steps | fixed: CPU s / unit strain | steps saved | "
                    "CPU saved |\n|---|---|---|---|---|---|---|---|---|\n")
            for r, cpu, steps in savings:
                st = float(r["steps"])
                f.write(f"| {r['scene']} | {r['knob']} {r['value']} | {fmt(r['error'])} | "
                        f"{st:.0f} | {fmt(r['cpu_s_per_unit_strain'])} | "
                        f"{fmt(steps, '.0f')} | {fmt(cpu)} | "
                        f"{fmt(1 - st/steps if steps else None, '.0%')} | "
                        f"{fmt(1 - r['cpu_s_per_unit_strain']/cpu if cpu else None, '.0%')} |\n")
        stopped = [r for r in rows if r["status"] != "ok"]
        if stopped:
            f.write("\nStopped runs (the guard's message):\n\n")
            for r in stopped:
                f.write(f"- {r['scene']}, {r['knob']} {r['value']}: {r['message']}\n")


def readRows(path):
    rows = list(csv.DictReader(open(path)))
    for r in rows:
        for k in ("error", "cpu_s_per_unit_strain", "segment_steps_per_cpu_s"):
            r[k] = float(r[k]) if r.get(k) not in (None, "") else None
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenes", default=",".join(SCENES))
    ap.add_argument("--quick", action="store_true", help="fewer deltaT values")
    ap.add_argument("--append", action="store_true",
                    help="keep the other scenes' rows of OUT/tradeStudy.csv, replace these")
    ap.add_argument("--only", metavar="REGEX",
                    help="run only the knob values whose 'knob value' matches (with --append)")
    ap.add_argument("--replot", metavar="CSV",
                    help="redraw the plots and tables of a written tradeStudy.csv, run nothing")
    ap.add_argument("--out", default=os.path.join(os.environ.get("FIBERFOAM_DIR", "."),
                                                  "docs", "tradeStudy"))
    ap.add_argument("--work", default=os.path.join(os.environ.get("FIBERFOAM_DIR", "."),
                                                   "platforms", "tradeStudy"))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    if a.replot:
        rows = readRows(a.replot)
        plots(rows, a.out)
        print(f"tradeStudy: redrew the plots of {a.replot} in {a.out}")
        return
    os.makedirs(a.work, exist_ok=True)
    t0 = time.time()
    rows = []
    for name in a.scenes.split(","):
        if name not in SCENES:
            sys.exit(f"tradeStudy: unknown scene {name}; known: {', '.join(SCENES)}")
        scene = SCENES[name]
        for k, (knob, value, settings) in enumerate(scene.knobs(a.quick)):
            if a.only and not re.search(a.only, f"{knob} {value}"):
                continue
            work = os.path.join(a.work, f"{name}-{knob}-{k}")
            try:
                r = scene.run(work, settings)
            except RuntimeError as e:      # a set-up or reference run that failed
                r = {"ok": False, "message": str(e), "measure": "", "segments": "", "steps": ""}
            row = {"scene": name, "knob": knob, "value": value,
                   "status": "ok" if r["ok"] else "stopped", "error": r.get("error"),
                   "measure": r["measure"], "segments": r["segments"], "steps": r["steps"],
                   "adaptive": "yes" if r.get("adaptive") else "", "message": r["message"]}
            if r["ok"]:
                cpu = r["cpu"]
                row["cpu_s_per_unit_strain"] = cpu/r["strain"]
                row["segment_steps_per_cpu_s"] = (r["segments"]*r["steps"]/cpu
                                                  if cpu > 0 else float("nan"))
            rows.append(row)
            print(f"{name:>10} {knob:>14} {value:>24}: {row['status']:>7}  error "
                  f"{fmt(row['error']):>9}  CPU/strain {fmt(row.get('cpu_s_per_unit_strain')):>9} s"
                  + (f"  ({r['message']})" if not r["ok"] else ""), flush=True)
    if a.append and os.path.isfile(os.path.join(a.out, "tradeStudy.csv")):
        names = set(a.scenes.split(","))
        new = {(r["scene"], r["knob"], r["value"]) for r in rows}
        rows = [r for r in readRows(os.path.join(a.out, "tradeStudy.csv"))
                if r["scene"] not in names
                or (a.only and (r["scene"], r["knob"], r["value"]) not in new)] + rows
    orders = observedOrders(rows)
    for scene, tag, slope, n in orders:
        print(f"observed order: {scene} {tag}: {slope:.2f} ({n} points)")
    wall = time.time() - t0
    note = ""
    if a.append:
        note = (f"; this run: {a.scenes}" + (f" (values matching {a.only})" if a.only else "")
                + ", the other rows kept from the earlier table")
    writeTables(rows, orders, a.out, wall, note)
    names = plots(rows, a.out)
    print(f"tradeStudy: wrote {a.out}/tradeStudy.csv, tradeStudy.md and {len(names)} plots "
          f"in {wall:.0f} s")


if __name__ == "__main__":
    main()
