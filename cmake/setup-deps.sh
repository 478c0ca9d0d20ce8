#!/usr/bin/env bash
# Installs exactly the Debian packages sphfrac needs that are missing, then obtains the
# Kokkos source (cmake/fetch-kokkos.sh). Safe to run again. `cmake/setup-deps.sh mpi` adds
# what the mpi preset needs: OpenMPI, Zoltan (Debian's Trilinos build of it) and the
# OpenMPI build of HDF5 (beside the serial one, which the other presets keep using).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

packages=(cmake g++ make patch xz-utils libeigen3-dev libhdf5-dev libgtest-dev
          libtomlplusplus-dev libcli11-dev python3-h5py python3-matplotlib python3-meshio python3-numpy
          python3-scipy)
if [ "${1:-}" = mpi ]; then
  packages+=(libopenmpi-dev openmpi-bin libtrilinos-zoltan-dev libhdf5-openmpi-dev)
elif [ -n "${1:-}" ]; then
  echo "setup-deps: unknown option '$1' (none, or mpi)" >&2
  exit 2
fi
"$root/cmake/install-packages.sh" setup-deps "${packages[@]}"

if [ -z "${SPHFRAC_USE_SYSTEM_KOKKOS:-}" ]; then
  "$root/cmake/fetch-kokkos.sh"
fi
