# fiberFoam: shared settings, sourced by etc/bashrc and bin/fiberFoam-setup.
# Not meant to be sourced on its own.
#
# FIBERFOAM_KIT_DIR  where the OpenFOAM v1912 headers + wmake kit is unpacked
#                    (default: ${XDG_CACHE_HOME:-$HOME/.cache}/fiberFoam/openfoam-v1912)

fiberFoam_kitDir()
{
    echo "${FIBERFOAM_KIT_DIR:-${XDG_CACHE_HOME:-${HOME:-/root}/.cache}/fiberFoam/openfoam-v1912}"
}

# The build Debian's openfoam package was made with; the kit must match it
fiberFoam_kitOptions="WM_COMPILER_TYPE=system WM_COMPILER=Gcc WM_PRECISION_OPTION=DP WM_LABEL_SIZE=32 WM_COMPILE_OPTION=Opt WM_MPLIB=SYSTEMOPENMPI"

# The OpenFOAM line and release we test; other ESI releases are allowed with a warning
fiberFoam_testedVersion=v1912

# Debian packages needed besides OpenFOAM (name:what-it-gives)
fiberFoam_basePackages="build-essential cmake flex libeigen3-dev liblapacke-dev liblapack-dev libgtest-dev googletest libbenchmark-dev python3-numpy python3-matplotlib paraview python3-paraview xvfb xauth shellcheck valgrind"
# Debian packages that make up the kit (only when no OpenFOAM is sourced)
fiberFoam_kitPackages="openfoam libopenfoam dpkg-dev"
