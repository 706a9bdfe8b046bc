#!/usr/bin/python3
"""denseShear benchmark: one run's log to a JSON line (appended to
results.jsonl next to the run), or --summary: the largest stable gdot dt of
each treatment.
    parse.py <run dir> <treatment> <gdot dt> <strain>
    parse.py --summary <dir of the runs>
    parse.py --neighbour <run dir> <variant> <gdot dt> <strain>: the
        neighbour list's builds per unit strain and the contacts phase's
        CPU s per step (profile), for a skin variant"""
import json
import os
import re
import sys

GDOT = 0.5


def parseRun(d, treatment, gdt, strain):
    log = open(os.path.join(d, "log.fiberFoam"), errors="replace").read()
    rc = int(open(os.path.join(d, "rc")).read().strip() or 1)
    # Per-step guard violations (the start-up check of the explicit rule is
    # not one: the scan runs above it on purpose)
    viol = [m for m in re.finditer(r"Cloud \S+ \(\d+\): ([^\n]*)", log)
            if "exceeds the explicit limit" not in m.group(1)]
    # What the run measured before its first violation (after it: garbage)
    before = log[:viol[0].start()] if viol else log
    tViol = re.findall(r": time ([-+0-9.eE]+)[,:]", before)
    viol = [m.group(1) for m in viol]
    times = [float(t) for t in re.findall(r": time ([-+0-9.eE]+), fibers", log)]
    walls = [float(t) for t in re.findall(r"wall time per step ([-+0-9.eE]+) s", log)]
    cpu = re.findall(r"ExecutionTime = ([-+0-9.eE]+) s  ClockTime = ([-+0-9.eE]+) s", log)
    tEnd = strain / GDOT
    reached = times[-1] if times else 0.0
    # One core: the run's CPU seconds (ExecutionTime, start-up included)
    # per unit strain; the machine is shared, so the clock per step (from
    # the progress lines) is given too
    cpuPerStrain = float(cpu[-1][0]) / (GDOT * reached) if cpu and reached > 0 else None
    clockPerStrain = (sum(walls) / len(walls)) / float(gdt) if walls else None
    prog = re.findall(r"contacts (\d+) \(segment pairs in the cut-off, (\d+) fiber pairs\)"
                      r"(?: \(\+ (\d+) wall\))?.*?\(([-+0-9.eE]+) segment-steps/s\)", log)
    rates = [float(p[3]) for p in prog if float(p[3]) > 0]
    loads = re.findall(r"largest pair load so far ([-+0-9.eE]+) N \(([-+0-9.eE]+) Aev,"
                       r" ([-+0-9.eE]+) eta shearRateRef L\^2\), overlap ([-+0-9.eE]+) m"
                       r" \(([-+0-9.eE]+) a\), fibers (\d+) and (\d+)", before)
    aev = re.search(r"contact Aev ([-+0-9.eE]+) N", log)
    limits = re.search(r"explicit limits: bending (\S+ ?s?|none), contact (\S+ s|none)", log)
    stable = (rc == 0 and not viol and reached >= tEnd * (1 - 1e-6))
    res = {
        "benchmark": f"denseShear/{treatment}/gdt{gdt}",
        "treatment": treatment,
        "gdot_dt": float(gdt),
        "strain": strain,
        "stable": stable,
        "strain_reached": GDOT * reached,
        "exit_code": rc,
        "guard_violations": len(viol),
        "first_violation": viol[0][:200] if viol else "",
        "strain_at_first_violation": GDOT * float(tViol[-1]) if viol and tViol else None,
        "wall_s_per_unit_strain": cpuPerStrain,
        "clock_s_per_unit_strain": clockPerStrain,
        "segment_steps_per_s": sum(rates) / len(rates) if rates else None,
        "segment_pairs_in_cutoff_last": int(prog[-1][0]) if prog else None,
        "fiber_pairs_last": int(prog[-1][1]) if prog else None,
        "wall_contacts_last": int(prog[-1][2]) if prog and prog[-1][2] else None,
        "Aev_N": float(aev.group(1)) if aev else None,
        "largest_pair_load_Aev": float(loads[-1][1]) if loads else None,
        "largest_pair_load_eta_gdot_L2": float(loads[-1][2]) if loads else None,
        "deepest_pair_overlap_a": float(loads[-1][4]) if loads else None,
        "guard_limits": limits.group(0) if limits else "",
    }
    print(json.dumps(res))
    with open(os.path.join(d, "..", "results.jsonl"), "a") as f:
        f.write(json.dumps(res) + "\n")


def summary(d):
    rows = [json.loads(l) for l in open(os.path.join(d, "results.jsonl"))]
    for t in ("explicit", "implicit"):
        mine = sorted((r for r in rows if r["treatment"] == t), key=lambda r: r["gdot_dt"])
        stable = [r for r in mine if r["stable"]]
        unstable = [r for r in mine if not r["stable"]]
        best = stable[-1] if stable else None
        out = {
            "benchmark": f"denseShear/{t}",
            "stable_gdot_dt": best["gdot_dt"] if best else None,
            "first_unstable_gdot_dt": unstable[0]["gdot_dt"] if unstable else None,
            "wall_s_per_unit_strain": best["wall_s_per_unit_strain"] if best else None,
            "clock_s_per_unit_strain": best["clock_s_per_unit_strain"] if best else None,
            "segment_steps_per_s": best["segment_steps_per_s"] if best else None,
            "largest_pair_load_Aev": best["largest_pair_load_Aev"] if best else None,
            "largest_pair_load_eta_gdot_L2": best["largest_pair_load_eta_gdot_L2"] if best else None,
            "deepest_pair_overlap_a": best["deepest_pair_overlap_a"] if best else None,
            "unstable_by": unstable[0]["first_violation"] if unstable else "",
        }
        print(json.dumps(out))


def scaling(d):
    log = open(os.path.join(d, "log.fiberFoam"), errors="replace").read()
    seg = re.findall(r"segments (\d+), contacts (\d+) \(segment pairs in the cut-off,"
                     r" (\d+) fiber pairs\).*?wall time per step ([-+0-9.eE]+) s", log)
    walls = sorted(float(s[3]) for s in seg[1:])
    cpu = re.findall(r"ExecutionTime = ([-+0-9.eE]+) s", log)
    prof = re.findall(r"profile over (\d+) steps, CPU s per step: gather \S+"
                      r" contacts (\S+) .*?, total (\S+);", log)
    builds = re.findall(r"\(neighbour-list builds (\d+)\)", log)
    n = int(seg[-1][0])
    med = walls[len(walls) // 2] if walls else None
    rss = None
    if os.path.exists(os.path.join(d, "rss.txt")):
        m = re.search(r"peakRSS_kB (\d+)", open(os.path.join(d, "rss.txt")).read())
        rss = int(m.group(1)) if m else None
    res = {
        "benchmark": f"denseShear/costPerSegmentStep/{n}",
        "segments": n,
        "segment_pairs_in_cutoff": int(seg[-1][1]),
        "fiber_pairs": int(seg[-1][2]),
        "clock_s_per_step_median": med,
        "ns_per_segment_step": 1e9 * med / n if med else None,
        "cpu_s_run": float(cpu[-1]) if cpu else None,
        "steps": len(seg),
        "list_builds": int(builds[-1]) if builds else None,
        "peak_rss_kib": rss,
    }
    if prof:
        res["cpu_s_per_step"] = float(prof[-1][2])
        res["contacts_cpu_s_per_step"] = float(prof[-1][1])
        res["us_per_segment_step_cpu"] = 1e6 * float(prof[-1][2]) / n
        res["us_per_segment_step_contacts"] = 1e6 * float(prof[-1][1]) / n
    print(json.dumps(res))
    with open("scaling.jsonl", "a") as f:
        f.write(json.dumps(res) + "\n")


def scalingSummary(d):
    runs = [json.loads(line) for line in open(os.path.join(d, "scaling.jsonl"))]
    runs = [r for r in runs if r.get("us_per_segment_step_cpu")]
    if not runs:
        sys.exit("no scaling run with a profile")
    cost = [r["us_per_segment_step_cpu"] for r in runs]
    cont = [r["us_per_segment_step_contacts"] for r in runs]
    r0, r1 = runs[-2:] if len(runs) > 1 else (runs[0], runs[0])
    print(json.dumps({
        "benchmark": "denseShear/costPerSegmentStep/summary",
        "segments": [r["segments"] for r in runs],
        "us_per_segment_step_cpu": cost,
        "cost_ratio_max_over_min": max(cost) / min(cost),
        "contacts_ratio_max_over_min": max(cont) / min(cont),
        "target_cost_ratio": 1.5,
        "kib_per_segment": ((r1["peak_rss_kib"] - r0["peak_rss_kib"])
                            / (r1["segments"] - r0["segments"])
                            if r1 is not r0 and r0["peak_rss_kib"] and r1["peak_rss_kib"]
                            else None),
    }))


def neighbour(d, variant, gdt, strain):
    log = open(os.path.join(d, "log.fiberFoam"), errors="replace").read()
    builds = re.findall(r"\(neighbour-list builds (\d+)\)", log)
    prof = re.findall(r"profile over (\d+) steps, CPU s per step: gather \S+"
                      r" contacts (\S+) .*?, total (\S+);", log)
    pairs = re.findall(r"contacts (\d+) \(segment pairs in the cut-off", log)
    cpu = re.findall(r"ExecutionTime = ([-+0-9.eE]+) s", log)
    times = [float(t) for t in re.findall(r": time ([-+0-9.eE]+), fibers", log)]
    reached = GDOT * times[-1] if times else 0.0
    nb = int(builds[-1]) if builds else None
    res = {
        "benchmark": f"denseShear/neighbour/{variant}/gdt{gdt}",
        "variant": variant,
        "gdot_dt": float(gdt),
        "strain_reached": reached,
        "steps": int(prof[-1][0]) if prof else None,
        "list_builds": nb,
        "list_builds_per_unit_strain": nb / reached if nb and reached > 0 else None,
        "list_builds_per_s_physical": nb / times[-1] if nb and times and times[-1] > 0 else None,
        "contacts_cpu_s_per_step": float(prof[-1][1]) if prof else None,
        "total_cpu_s_per_step": float(prof[-1][2]) if prof else None,
        "contacts_share": float(prof[-1][1]) / float(prof[-1][2]) if prof else None,
        "segment_pairs_in_cutoff_last": int(pairs[-1]) if pairs else None,
        "wall_s_per_unit_strain": float(cpu[-1]) / reached if cpu and reached > 0 else None,
    }
    # The skins the rule chose (skin auto runs: the dump hook's headers)
    skins = []
    sd = os.path.join(d.rstrip("/") + "-skins", "skins")
    if os.path.isdir(sd):
        for f in sorted(os.listdir(sd)):
            with open(os.path.join(sd, f)) as h:
                m = re.search(r" skin (\S+) cutoff", h.readline())
                if m:
                    skins.append(float(m.group(1)))
    if skins:
        res["skin_m_mean"] = sum(skins) / len(skins)
        res["skin_m_range"] = [min(skins), max(skins)]
    print(json.dumps(res))


if __name__ == "__main__":
    if sys.argv[1] == "--neighbour":
        neighbour(sys.argv[2], sys.argv[3], sys.argv[4], float(sys.argv[5]))
    elif sys.argv[1] == "--scaling":
        scaling(sys.argv[2])
    elif sys.argv[1] == "--scalingSummary":
        scalingSummary(sys.argv[2])
    elif sys.argv[1] == "--summary":
        summary(sys.argv[2])
    else:
        parseRun(sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]))
