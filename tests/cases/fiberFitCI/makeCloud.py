#!/usr/bin/python3
"""The dilute cloud of the fiberFitCI case test: N straight fibers (rp 10,
d 0.01 m, L 0.1 m, 4 segments) in the x-y plane, centres on y = z = 0 (zero
velocity of the simple shear) 0.2 m apart in x (twice their length: no
contact whatever their angles), in-plane angles (k + 1/2) pi/N plus a fixed
pseudo-random jitter of up to a tenth of that spacing (seed 3): a near-isotropic
planar set. With --3d the directions are out of the plane too: polar
angles arccos of (k + 1/2)/N spread over [-1, 1] (shuffled by 11 k mod N),
the same in-plane angles. fiberSeed's csv format: fiberId,x,y,z of the
hinges."""
import math
import random
import sys

N, d, rp, nSeg = 19, 0.01, 10.0, 4
L = rp*d
rng = random.Random(3)
print("# fiberFitCI case test: fiberId,x,y,z of the hinges [m]")
print("fiberId,x,y,z")
for f in range(N):
    xc = (f - (N - 1)/2)*0.2
    # the angles (k + 1/2) pi/N in a shuffled order along x (k = 7 f mod N)
    a = ((f*7) % N + 0.5 + 0.2*(rng.random() - 0.5))*math.pi/N
    c = 2*((f*11) % N + 0.5)/N - 1 if "--3d" in sys.argv else 0.0
    r = math.sqrt(1 - c*c)
    for i in range(nSeg + 1):
        s = -L/2 + i*L/nSeg
        print(f"{f},{xc + s*r*math.cos(a):.15g},{s*r*math.sin(a):.15g},{s*c:.15g}")
