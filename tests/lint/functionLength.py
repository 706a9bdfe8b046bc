#!/usr/bin/python3
"""Functions of the OpenFOAM layer longer than a limit (default 80 lines).

A function is an OpenFOAM-style definition: a line at column 0 that opens
with "{" after its signature, to the matching "}" at column 0. Lists each
function over the limit (file:line, name, length) and exits 1 if any.
Usage: functionLength.py [--max N] DIR...
"""
import pathlib
import re
import sys

args = sys.argv[1:]
limit = 80
if args[:1] == ["--max"]:
    limit = int(args[1])
    args = args[2:]

long_ones = []
for root in args:
    for path in sorted(pathlib.Path(root).rglob("*.[CH]")):
        if "lnInclude" in path.parts:
            continue
        lines = path.read_text(errors="replace").splitlines()
        i = 0
        while i < len(lines):
            if lines[i] == "{":
                # The signature: back to the first line at column 0 that is
                # not a parameter list line
                j = i - 1
                while j > 0 and (lines[j].startswith((" ", ")", "(", ":"))
                                 or not lines[j]):
                    j -= 1
                k = i + 1
                while k < len(lines) and lines[k] != "}" \
                        and not lines[k].startswith("}"):
                    k += 1
                name = re.sub(r"\s+", " ", lines[j]).strip()
                n = k - i + 1
                is_scope = re.match(r"(namespace|struct|class|enum)\b", name)
                if n > limit and not is_scope:
                    long_ones.append(f"{path}:{j + 1}: {name} ({n} lines)")
                i = k
            i += 1

for entry in long_ones:
    print(entry)
print(f"functionLength: {len(long_ones)} function(s) longer than {limit} lines")
sys.exit(1 if long_ones else 0)
