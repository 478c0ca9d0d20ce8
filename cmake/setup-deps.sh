#!/usr/bin/env bash
# Installs exactly the Debian packages sphfrac needs that are missing, then obtains the
# Kokkos source (cmake/fetch-kokkos.sh). Safe to run again.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

packages=(cmake g++ make patch xz-utils libeigen3-dev libhdf5-dev libgtest-dev
          libtomlplusplus-dev libcli11-dev python3-h5py python3-matplotlib python3-numpy)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup-deps: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup-deps: all Debian packages present"
fi

if [ -z "${SPHFRAC_USE_SYSTEM_KOKKOS:-}" ]; then
  "$root/cmake/fetch-kokkos.sh"
fi
