#!/usr/bin/python3
"""Writes <case>/<t>/U for the timeSeries test: U = (u(t), 0, 0) uniform,
u at the written times TIMES (piecewise linear in between)."""
import sys

TIMES = [(0, 0.2), (1, 0.5), (2.5, 0.1), (4, 0.3)]


def write(case):
    for t, u in TIMES:
        import os
        os.makedirs(f"{case}/{t:g}", exist_ok=True)
        with open(f"{case}/{t:g}/U", "w") as f:
            f.write("FoamFile\n{\n    version 2.0;\n    format ascii;\n"
                    "    class volVectorField;\n"
                    f"    location \"{t:g}\";\n    object U;\n}}\n"
                    "dimensions [0 1 -1 0 0 0 0];\n"
                    f"internalField uniform ({u!r} 0 0);\n"
                    "boundaryField\n{\n"
                    f"    top {{ type fixedValue; value uniform ({u!r} 0 0); }}\n"
                    f"    bottom {{ type fixedValue; value uniform ({u!r} 0 0); }}\n"
                    "    left { type cyclic; }\n    right { type cyclic; }\n"
                    "    frontAndBack { type empty; }\n}\n")


if __name__ == "__main__":
    write(sys.argv[1])
