#!/usr/bin/python3
"""The restart case: four fibers (4 and 2 segments) in simple shear: a pair
slides past each other inside the contact cut-off, one fiber touches a wall.
Contacts, Coulomb friction, wallPlanes, breakage (period 3; sigmaU 40 gives
theta_crit = 0.02 rad on the 0.5 m segments: two hinges break near t = 0.85,
after the restart time 0.5), flexible linearHinge bending (explicit, so the
AB2 history is the full rate) and AB2; binary output every 100 steps."""
import sys

import numpy as np

sys.path.insert(0, sys.argv[2])
from fiberCases import makeCase, cloudDict, straight

case = sys.argv[1]
fibers = [straight((-0.9, 0.08, 0.0), (1, 0.15, 0.02), 2.0, 4),
          straight((-0.6, -0.12, 0.01), (1, -0.2, 0.0), 2.0, 4),
          # a pair sliding past each other inside the cut-off all the time
          # (axes 0.136 apart, just beyond the cut-off 2.69 a = 0.1345)
          straight((-0.35, 0.068, -0.3), (1, 0, 0), 0.6, 2),
          straight((0.15, -0.068, -0.3), (1, 0, 0), 0.6, 2)]
cloud = cloudDict("flow simpleShear; shearRate 1; nu 1;",
                  material="rho 1; E 2e4; sigmaU 40;",
                  bending="linearHinge implicit false;",
                  # (Aev: eta gdot l^2 of the 0.5 m segments, the scale this
                  # case's breakages were set up with; the default is now
                  # eta gdot L^2, docs/core-contact.md)
                  contact="excludedVolume nu 1; shearRateRef 1; Aev 0.25;",
                  friction="coulomb mu 0.3;",
                  wall="wallPlanes",
                  breakage="criticalAngle breakagePeriod 3;")
makeCase(case, (-3, -0.6, -0.6), (3, 0.6, 0.6), (12, 6, 6),
         {"walls": ("wall", ["ymin", "ymax", "zmin", "zmax"]),
          "ends": ("patch", ["xmin", "xmax"])},
         fibers, 0.1, cloud, endTime=1.0, deltaT=0.005, writeInterval=100,
         writeFormat="binary", logInterval=20)
