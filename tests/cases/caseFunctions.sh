# shellcheck shell=bash
# fiberFoam case tests: shared functions. Source from a test's run.sh:
#   . "$(dirname "$0")/../caseFunctions.sh" "$1"
# Sets up the environment, makes a fresh run directory $runDir and cd's there.
# Every missing tool or failed step is a failure with a message, never a skip.

fail()
{
    echo "TEST FAILED: $*" 1>&2
    exit 1
}

testDir="$(cd "$(dirname "${BASH_SOURCE[1]}")" && pwd)"
_projectDir="$(cd "$testDir/../../.." && pwd)"
runDir="${1:?usage: run.sh <run directory>}"

# shellcheck disable=SC1091
. "$_projectDir/etc/bashrc" || fail "could not source $_projectDir/etc/bashrc"

PYTHON=/usr/bin/python3     # Debian's, which has numpy and matplotlib
[ -x "$PYTHON" ] || fail "$PYTHON is missing (run bin/fiberFoam-setup)"

requireTools()
{
    local t
    for t in "$@"
    do
        command -v "$t" >/dev/null 2>&1 || fail "required tool '$t' not found on PATH (run ./Allwmake, or bin/fiberFoam-setup)"
    done
}

# Run an OpenFOAM program, its output in log.<name>[.<suffix>]; fail on error
runStep()
{
    local suffix=""
    if [ "$1" = "-s" ]
    then
        suffix=".$2"
        shift 2
    fi
    local app="$1"
    local log
    log="log.$(basename "$app")$suffix"
    "$@" >"$log" 2>&1 || { tail -30 "$log" 1>&2; fail "$* failed (log: $runDir/$log)"; }
}

# Copy a tutorial (or any case) into a fresh run directory and go there
freshCase()
{
    rm -rf "$runDir"
    mkdir -p "$runDir"
    cp -r "$1"/. "$runDir"/
    cd "$runDir" || fail "cannot enter $runDir"
}
