#!/bin/bash
# bin/fiberFoam-setup with an OpenFOAM already sourced: it uses that
# OpenFOAM as it is (no kit is made, no OpenFOAM package is installed), warns
# for another ESI release, and stops with one clear sentence for a non-ESI
# OpenFOAM or one without wmake.
. "$(dirname "$0")/../caseFunctions.sh" "$1"

rm -rf "$runDir"
mkdir -p "$runDir"
cd "$runDir" || fail "cannot enter $runDir"
setup="$FIBERFOAM_DIR/bin/fiberFoam-setup"
# The kit sourced by etc/bashrc plays the user's OpenFOAM; the kit directory
# setup would use is pointed somewhere else, so any kit work would show there
export FIBERFOAM_SETUP_DIR="$runDir/setup"
export FIBERFOAM_KIT_DIR="$runDir/no-kit"
pkgsBefore="$(dpkg-query -W -f='${Package} ${Version}\n' 'openfoam*' 'libopenfoam*' 2>/dev/null)"

"$setup" >log.user 2>&1 || { cat log.user; fail "setup with a sourced OpenFOAM failed"; }
grep -q "using the sourced OpenFOAM at $WM_PROJECT_DIR" log.user || fail "setup did not say it uses the sourced OpenFOAM"
grep -q "OK: OpenFOAM programs compile and run" log.user || fail "setup did not verify by compiling a program"
[ ! -e "$FIBERFOAM_KIT_DIR" ] || fail "setup made a kit although an OpenFOAM was sourced"
[ "$pkgsBefore" = "$(dpkg-query -W -f='${Package} ${Version}\n' 'openfoam*' 'libopenfoam*' 2>/dev/null)" ] \
    || fail "setup changed the OpenFOAM packages"

# Idempotent: the second run only checks
"$setup" >log.user2 2>&1 || fail "second setup run failed"
grep -q "everything is in place" log.user2 || fail "second setup run did not find everything in place"
grep -q "verifying" log.user2 && fail "second setup run verified again"

# Another ESI release: a warning, not an error
WM_PROJECT_VERSION=v2312 "$setup" >log.otherESI 2>&1 || { cat log.otherESI; fail "setup refused another ESI release"; }
grep -q "WARNING: fiberFoam is tested with v1912" log.otherESI || fail "no warning for another ESI release"

# Foundation line: one clear sentence, non-zero exit
if WM_PROJECT_VERSION=11 "$setup" >log.foundation 2>&1; then fail "setup accepted OpenFOAM 11 (Foundation)"; fi
grep -q "ERROR: the sourced OpenFOAM (11 at .*) is not an ESI release" log.foundation || { cat log.foundation; fail "unclear message for a Foundation OpenFOAM"; }
[ "$(wc -l < log.foundation)" -le 2 ] || { cat log.foundation; fail "more than the sentence for a Foundation OpenFOAM"; }

# An installation without wmake (a binary-only package)
mkdir -p fakeFoam/etc
if WM_PROJECT_DIR="$runDir/fakeFoam" "$setup" >log.nowmake 2>&1; then fail "setup accepted an OpenFOAM without wmake"; fi
grep -q "has no wmake" log.nowmake || { cat log.nowmake; fail "unclear message for an OpenFOAM without wmake"; }

# Kit mode, failures that must end in one sentence (fake tools on PATH)
unset WM_PROJECT_DIR
mkdir -p fakebin
realId="$(command -v id)"
# a user without root and without sudo, with a package missing
cat >fakebin/id <<FAKE
#!/bin/sh
[ "\$1" = "-u" ] && { echo 1000; exit 0; }
exec "$realId" "\$@"
FAKE
cat >fakebin/sudo <<'FAKE'
#!/bin/sh
exit 1
FAKE
cat >fakebin/dpkg-query <<'FAKE'
#!/bin/sh
exit 1
FAKE
chmod +x fakebin/*
if PATH="$runDir/fakebin:$PATH" "$setup" >log.noroot 2>&1; then fail "setup went on without root, sudo or packages"; fi
grep -q "ERROR: installing .* needs root or password-less sudo" log.noroot || { cat log.noroot; fail "unclear message without root"; }
[ "$(grep -c ERROR log.noroot)" -eq 1 ] || { cat log.noroot; fail "more than one error without root"; }

# no network to the archive, with a half-unpacked cache left behind
rm fakebin/id fakebin/sudo fakebin/dpkg-query
cat >fakebin/apt-get <<'FAKE'
#!/bin/sh
echo "E: Failed to fetch (no network)" 1>&2
exit 100
FAKE
chmod +x fakebin/apt-get
mkdir -p "$FIBERFOAM_KIT_DIR.partial/openfoam-1912.200626/src" "$FIBERFOAM_KIT_DIR/src"
if PATH="$runDir/fakebin:$PATH" "$setup" >log.nonet 2>&1; then fail "setup went on without network"; fi
grep -qE "ERROR: .*(no network to the package archive|no network to the archive)" log.nonet || { cat log.nonet; fail "unclear message without network"; }
[ "$(grep -c ERROR log.nonet)" -eq 1 ] || { cat log.nonet; fail "more than one error without network"; }
grep -q "incomplete or stale" log.nonet || { cat log.nonet; fail "the half-unpacked kit was not noticed"; }

echo "setupModes: passed"
