#!/usr/bin/env bash
# Install the Debian packages lash needs, only those that are missing.
# Usage: scripts/install-deps.sh [--with-firmware] [--with-fuzz]
set -euo pipefail
pkgs=(cmake make g++ libeigen3-dev libboost-dev libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
      libsqlite3-dev libgtest-dev libgmock-dev libbenchmark-dev pybind11-dev python3-dev python3-numpy python3-matplotlib python3-pytest)
# MPI sweeps (`lash sweep` under mpirun, tests/sweep_mpi.cmake) are optional and skip cleanly without
# Open MPI: apt-get install libopenmpi-dev openmpi-bin
# Firmware tests (tests/firmware.cmake) are optional and skip cleanly without these: about 100 MB to
# download and ~0.9 GB installed (qemu-system-arm pulls in many libraries), ~1 min on the build machine.
# libstdc++-arm-none-eabi-dev supplies the C++ headers the Cortex-M build needs (nothing is linked).
for a in "$@"; do [[ "$a" == "--with-firmware" ]] && LASH_WITH_FIRMWARE=1; done
if [[ "${LASH_WITH_FIRMWARE:-0}" == "1" ]]; then
  pkgs+=(gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-dev qemu-system-arm)
fi
# The sanitizer build and the libFuzzer targets (cmake/sanitizers.cmake, preset "sanitize") are optional
# too: clang-14 with libFuzzer and its sanitizer runtimes; .ci/run asks for them (LASH_WITH_FUZZ=1).
for a in "$@"; do [[ "$a" == "--with-fuzz" ]] && LASH_WITH_FUZZ=1; done
if [[ "${LASH_WITH_FUZZ:-0}" == "1" ]]; then
  pkgs+=(clang-14 libfuzzer-14-dev libclang-rt-14-dev)
fi
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#pkgs[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
