#!/usr/bin/env bash
# Installs the Debian 12 packages one path of liftdyn needs, and no more:
#   install-deps.sh program    the compiler, CMake and the libraries the program links (scripts/batch.sh)
#   install-deps.sh test       + GoogleTest, Open MPI, Python (pybind11, NumPy, pytest, matplotlib, pandas), ccache
#                              and clang-format: the Release suite of scripts/test.sh, including pytest, the MPI
#                              tests and the figures
#   install-deps.sh extended   + clang-14 and its libFuzzer/sanitizer runtime (scripts/test.sh --extended;
#                              libomp-14-dev because SUNDIALS's CMake package looks for OpenMP with the
#                              compiler in use)
#   install-deps.sh bench      + Google Benchmark and SciPy (bench/run_benchmarks.sh, the side-by-side scripts)
#   install-deps.sh all        every package above (the default)
# Several tiers may be named. Idempotent: packages already present are left as they are, and apt is not
# touched when nothing is missing. Run as root (or with sudo).
set -euo pipefail
program=(build-essential cmake libeigen3-dev libsundials-dev libnlopt-cxx-dev libnlopt-dev libcli11-dev libfmt-dev
  nlohmann-json3-dev)
test=("${program[@]}" pkg-config ccache clang-format libgtest-dev libopenmpi-dev openmpi-bin python3 python3-dev
  python3-numpy python3-matplotlib python3-pandas python3-pytest python3-mypy python3-nbclient
  python3-ipykernel pybind11-dev)
extended=("${test[@]}" clang-14 libclang-rt-14-dev libomp-14-dev)
bench=("${test[@]}" libbenchmark-dev python3-scipy)

tiers=("$@")
[ ${#tiers[@]} -gt 0 ] || tiers=(all)
packages=()
for tier in "${tiers[@]}"; do
  case "$tier" in
    program) packages+=("${program[@]}") ;;
    test) packages+=("${test[@]}") ;;
    extended) packages+=("${extended[@]}") ;;
    bench) packages+=("${bench[@]}") ;;
    all) packages+=("${extended[@]}" "${bench[@]}") ;;
    *)
      echo "install-deps: unknown tier '$tier' (program, test, extended, bench or all)" >&2
      exit 2
      ;;
  esac
done

missing=()
for p in $(printf '%s\n' "${packages[@]}" | sort -u); do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: the ${tiers[*]} packages are present" >&2
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
log="${LIFTDYN_INSTALL_LOG:-/tmp/liftdyn-install-deps.log}"
echo "install-deps: installing ${#missing[@]} packages for ${tiers[*]} (log: $log)" >&2
if ! { $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq \
  --no-install-recommends "${missing[@]}"; } > "$log" 2>&1; then
  tail -n 30 "$log" >&2
  echo "install-deps: apt-get failed; the whole log is $log" >&2
  exit 1
fi
