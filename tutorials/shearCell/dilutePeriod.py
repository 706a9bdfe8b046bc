#!/usr/bin/python3
"""The dilute oscillation of a shear cell (1 %): A = <ee> of fibers that
rarely touch repeats every half Jeffery period (strain pi (re + 1/re)).
Measured: the lag T in strain (20..60) that minimises the mean
|A(s + T) - A(s)|^2 over s (A.csv of shearCellPost.py), refined by a
parabola through the three lowest samples. Theory: re of the model
(beadChain sqrt((N_b^2 + 1)/2), N_b = round(L/d); slenderBody Cox).
Writes dilutePeriod.csv. Usage: dilutePeriod.py CASE"""
import math
import sys

import numpy as np

sys.path.insert(0, sys.path[0])
from shearCellPost import readDict, effectiveRe  # noqa: E402

case = sys.argv[1]
_, _, d, L, model = readDict(case)
re_ = effectiveRe(model, L, d)
half = math.pi*(re_ + 1/re_)
A = np.loadtxt(f"{case}/A.csv", delimiter=",", skiprows=1)
s = A[:, 0]
ds = s[1] - s[0]
lags = np.arange(int(20/ds), min(int(60/ds), len(s) - int(10/ds)))
if len(lags) < 3:
    print(f"dilutePeriod: the run (strain {s[-1]}) is too short for lags 20..60")
    sys.exit(1)
err = np.array([((A[k:, 1:] - A[:-k, 1:])**2).sum(1).mean() for k in lags])
i = int(np.clip(err.argmin(), 1, len(err) - 2))
y0, y1, y2 = err[i - 1:i + 2]
den = y0 - 2*y1 + y2
shift = 0.5*(y0 - y2)/den if den > 0 else 0.0
T = (lags[i] + shift)*ds
with open(f"{case}/dilutePeriod.csv", "w") as f:
    f.write("model,re,halfPeriodTheory,halfPeriodMeasured\n")
    f.write(f"{model},{re_},{half},{T}\n")
print(f"dilutePeriod {case}: {model}, re {re_:.4g}: A repeats after strain "
      f"{T:.4g} (half Jeffery period {half:.4g}; {100*(T/half - 1):+.2f} %)")
