#!/usr/bin/python3
"""Writes the fiberSeed CSV of the snakeOrbit tutorial: one fiber of aspect
ratio rp, diameter d, in nSeg equal segments, in the x-y plane, centred at
the origin (the stagnation point of the planar extension, the zero-velocity
line of the shear), its chord at `angle` degrees from x, with a tiny bow in
the plane: hinge angles theta_j = bow sin(pi s_j/L) at the interior hinges
(s_j their arc length), a half-sine bow mirror-symmetric about the middle,
whose largest hinge angle is `bow` [rad] (the middle hinge for even nSeg).
The directions are phi_i = chord + the partial sums of theta, shifted so
that they are antisymmetric about the middle: the chord stays exactly at
`angle` and the shape is exactly mirror-symmetric about the normal through
the centre.

    makeFiber.py [--rp 40] [--d 0.01] [--segments 16] [--angle 90] [--bow 1e-4]
"""
import argparse
import math

parser = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("--rp", type=float, default=40)
parser.add_argument("--d", type=float, default=0.01, help="diameter [m]")
parser.add_argument("--segments", type=int, default=16)
parser.add_argument("--angle", type=float, default=90,
                    help="chord direction, degrees from x in the x-y plane")
parser.add_argument("--bow", type=float, default=1e-4,
                    help="largest hinge angle of the half-sine bow [rad]")
args = parser.parse_args()

N = args.segments
L = args.rp*args.d
l = L/N
theta = [args.bow*math.sin(math.pi*j*l/L) for j in range(1, N)]
# segment angles (turning by -theta_j, towards +x for a fiber along +y)
phi = [0.0]
for t in theta:
    phi.append(phi[-1] - t)
mean = 0.5*(phi[0] + phi[-1])
phi = [math.radians(args.angle) + (f - mean) for f in phi]
# hinges from the first one, then centred (segment-length weighted centres)
x = [(0.0, 0.0)]
for f in phi:
    x.append((x[-1][0] + l*math.cos(f), x[-1][1] + l*math.sin(f)))
cx = sum(0.5*(x[i][0] + x[i + 1][0]) for i in range(N))/N
cy = sum(0.5*(x[i][1] + x[i + 1][1]) for i in range(N))/N
print("# snakeOrbit fiber: fiberId,x,y,z of the hinges [m]")
print(f"# rp {args.rp:g}, d {args.d:g} m, {N} segments, chord at {args.angle:g} deg,"
      f" half-sine bow, largest hinge angle {args.bow:g} rad")
print("fiberId,x,y,z")
for px, py in x:
    print(f"0,{px - cx:.17g},{py - cy:.17g},0")
