#!/bin/bash
#------------------------------------------------------------------------------
# fiberFoam benchmark (issue 12, section 3): the instructions each sub-model
# costs on and off, counted by callgrind (subModelCost.py; about 4 minutes).
#   run.sh runDir [name filter regex]
#------------------------------------------------------------------------------
here="$(cd "${0%/*}" && pwd)" || exit 1
echo "subModelCost" | grep -Eq -- "${2:-.}" || exit 0
command -v valgrind >/dev/null || { echo "subModelCost: valgrind not found (bin/fiberFoam-setup installs it)" >&2; exit 1; }
exec /usr/bin/python3 "$here/subModelCost.py" "$1"
