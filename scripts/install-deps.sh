#!/usr/bin/env bash
# Installs the Debian packages gts needs (build, tests, benches, plots, format-check). Idempotent:
# apt-get runs only when a package is missing. Needs root (or sudo).
set -euo pipefail
PKGS=(build-essential cmake pkg-config
      libeigen3-dev coinor-libipopt-dev libnlopt-cxx-dev libnlopt-dev libceres-dev
      catch2 libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libbenchmark-dev
      gnuplot-nox python3 python3-numpy python3-scipy clang-format git)
# The Python module (python/), its pytest suite and its example (pandas, matplotlib).
PKGS+=(python3-dev pybind11-dev python3-pybind11 python3-pytest python3-pandas python3-matplotlib)
# gts batch on MPI ranks (mpirun -np N gts batch; the build works without it).
PKGS+=(libopenmpi-dev openmpi-bin)
# --sanitize (make sanitize, make fuzz): Clang and its sanitizer/libFuzzer runtimes.
if [ "${1:-}" = --sanitize ]; then PKGS=(clang libclang-rt-14-dev); fi
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PKGS[@]} packages present"
  exit 0
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; fi
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -q
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
