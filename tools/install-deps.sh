#!/usr/bin/env bash
# Installs the Debian packages blue needs, only those missing (idempotent). Needs root or sudo.
#   tools/install-deps.sh            build and test dependencies (with `import blue`: pybind11, and
#                                    numpy, pytest, matplotlib for Debian's /usr/bin/python3)
#   BLUE_WITH_BROWSER=1 tools/...    also Chromium, for the report's browser test
#   BLUE_WITH_FUZZ=1 tools/...       also clang and its sanitizer/libFuzzer runtimes (tools/fuzz)
#   BLUE_WITH_PEERS=1 tools/...      also Orocos KDL, the peer of tools/bench/dynamics/bench_kdl
#   BLUE_WITHOUT_PETSC=1 tools/...   without PETSc + Open MPI (~115 packages; blue topopt 3d
#                                    --solver petsc and its tests are then not built)
set -euo pipefail
packages=(build-essential cmake ninja-build pkg-config
          libeigen3-dev libcgal-dev libnlopt-dev libnlopt-cxx-dev libassimp-dev catch2
          libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libfmt-dev libboost-dev libgmp-dev libmpfr-dev
          libsuitesparse-dev coinor-libipopt-dev libopenblas-dev libminizip-dev libzip-dev zlib1g-dev libpng-dev libmujoco-dev liburdfdom-dev
          pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib)
# The optional PETSc/MPI backend of blue topopt 3d (topopt/petsc) and mpiexec for its tests.
if [ "${BLUE_WITHOUT_PETSC:-0}" != 1 ]; then packages+=(petsc-dev libopenmpi-dev openmpi-bin); fi
if [ "${BLUE_WITH_BROWSER:-0}" = 1 ]; then packages+=(chromium fonts-dejavu-core); fi
if [ "${BLUE_WITH_FUZZ:-0}" = 1 ]; then packages+=(clang libclang-rt-14-dev); fi
if [ "${BLUE_WITH_PEERS:-0}" = 1 ]; then packages+=(liborocos-kdl-dev); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
