#!/usr/bin/env bash
# Installs hydrobem's build dependencies (Debian 12 packages only) when missing.
# Usage: scripts/setup.sh        (as root, or with sudo available)
#        scripts/setup.sh fuzz   also clang-14 with libFuzzer and its OpenMP (scripts/fuzz.sh)
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libopenblas-dev liblapacke-dev
  libassimp-dev libtomlplusplus-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libfftw3-dev nlohmann-json3-dev libnetcdf-dev
  zlib1g-dev libssl-dev   # a sweep's checkpoint: CRC-32 of its records, SHA-256 of its run
  libsuitesparse-dev   # UMFPACK: the iterative solver's near-field preconditioner (panel/)
  python3-xarray python3-netcdf4   # our NetCDF files as xarray users see them; the Python module
  python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib  # python/, its tests, examples
  libopenmpi-dev openmpi-bin   # mpirun -n P hydrobem solve (optional in the build: HYDROBEM_MPI)
)
[[ ${1:-} != fuzz ]] || packages+=(clang-14 libclang-rt-14-dev libomp-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -q
  $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
