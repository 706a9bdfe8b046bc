#!/usr/bin/python3
"""Writes the fiberSeed CSV of the jefferyOrbit tutorial: straight fibers of
aspect ratios rp (default 10 20 30 40), diameter d, each in nSeg equal
segments, centred at y = z = 0 (zero velocity of the Couette flow) and
spaced 1 m apart in x, all starting along the flow (x). With --translating
one more fiber (rp 20) is centred at y = 0.25 m: it is carried at 0.25 m/s
through the periodic (cyclic) ends of the channel, about nine times in
140 s, with the same orbit.

    makeFibers.py [--rp 10 20 30 40] [--d 0.01] [--segments 4] [--translating]
"""
import argparse

parser = argparse.ArgumentParser(description=__doc__)
parser.add_argument("--rp", type=float, nargs="+", default=[10, 20, 30, 40])
parser.add_argument("--d", type=float, default=0.01, help="diameter [m]")
parser.add_argument("--segments", type=int, default=4)
parser.add_argument("--translating", action="store_true",
                    help="add a fiber (rp 20) at y = 0.25 m")
args = parser.parse_args()

print("# jefferyOrbit fibers: fiberId,x,y,z of the hinges [m]")
print(f"# d {args.d} m, {args.segments} segments per fiber")
print("fiberId,x,y,z")
n = len(args.rp)
# centres 1 m apart about x = 0, off the cell faces (cells 0.1 m wide)
fibers = [(rp, (f - (n - 1)/2) + 0.05, 0.0) for f, rp in enumerate(args.rp)]
if args.translating:
    fibers.append((20, 0.05, 0.25))
for f, (rp, xc, yc) in enumerate(fibers):
    L = rp*args.d
    print(f"# fiber {f}: rp {rp:g}, L {L:g} m, centre ({xc:g} {yc:g} 0)")
    for i in range(args.segments + 1):
        x = xc - L/2 + i*L/args.segments
        print(f"{f},{x:.12g},{yc:g},0")
