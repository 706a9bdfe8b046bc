#!/usr/bin/python3
"""Compare the fiber render with the empty-cloud render of the same view.

The fibers are drawn as flat pure-red points of 12 px; the outline is black
and the background white. A pixel counts as fiber colour when R > 0.8 and
G, B < 0.2 (anti-aliasing blends only at the rims). Pass if the fiber render
has at least nSeg * 20 such pixels (each point covers ~12^2 = 144 px, even
partly hidden or overlapping points leave far more than 20 each) and the
empty render has none.
"""
import sys

import matplotlib.image as mpimg
import numpy as np

fibers, empty, nSeg = sys.argv[1], sys.argv[2], int(sys.argv[3])


def redPixels(png):
    img = mpimg.imread(png)[..., :3].astype(float)
    if img.max() > 1.0:
        img /= 255.0
    return int(np.count_nonzero((img[..., 0] > 0.8) & (img[..., 1] < 0.2) & (img[..., 2] < 0.2))), img


nF, imgF = redPixels(fibers)
nE, imgE = redPixels(empty)
dark = int(np.count_nonzero(imgE.sum(axis=2) < 0.6))
print(f"fiber-coloured pixels: fibers {nF}, empty {nE}; outline pixels in empty view {dark}")
ok = True
if dark == 0:
    print("FAIL: the empty view shows no mesh outline: the view is not the case")
    ok = False
if nF < 20 * nSeg:
    print(f"FAIL: fewer than {20 * nSeg} fiber-coloured pixels")
    ok = False
if nE != 0:
    print("FAIL: the empty-cloud view has fiber-coloured pixels")
    ok = False
sys.exit(0 if ok else 1)
