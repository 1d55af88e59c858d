#!/usr/bin/env bash
# Installs every Debian 12 package liftdyn needs to build, test, benchmark and draw its figures
# (clang-14 and libclang-rt-14-dev build the libFuzzer harnesses; libomp-14-dev because SUNDIALS's
# CMake package looks for OpenMP with the compiler in use).
# Idempotent: packages already present are left as they are. Run as root (or with sudo).
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libsundials-dev libnlopt-cxx-dev libnlopt-dev
  libgtest-dev libcli11-dev libfmt-dev nlohmann-json3-dev libbenchmark-dev
  libopenmpi-dev openmpi-bin
  clang-format python3 python3-numpy python3-scipy python3-matplotlib
  ccache clang-14 libclang-rt-14-dev libomp-14-dev
  python3-dev pybind11-dev python3-pytest
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present" >&2
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "install-deps: installing ${missing[*]}" >&2
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
