#!/usr/bin/env bash
# Configures and builds liftdyn (Release, two jobs) in build/, or in the directory LIFTDYN_BUILD_DIR names.
#   build.sh              the library, the program, the tests and the Python module for Debian's
#                         /usr/bin/python3 (pybind11-dev, python3-numpy and python3-pytest serve it), so
#                         ctest also runs the pytest suite
#   build.sh --program    the library and the program only (the main job, scripts/batch.sh)
# Further arguments go to the configure step (e.g. -DLIFTDYN_PYTHON=OFF). Uses ccache when it is installed.
# With LIFTDYN_BUILD_LOG=FILE the configure and build output goes to FILE, and its end is shown on failure.
set -euo pipefail
cd "$(dirname "$0")/.."
dir="${LIFTDYN_BUILD_DIR:-build}"
# ccache hashes paths relative to the checkout, so another clone of the same tree reuses its objects.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
# The test programs share a precompiled header (tests/CMakeLists.txt); ccache caches such compiles only
# with this sloppiness.
export CCACHE_SLOPPINESS="${CCACHE_SLOPPINESS:-pch_defines,time_macros,include_file_mtime,include_file_ctime}"
configure=(-DCMAKE_BUILD_TYPE=Release -DLIFTDYN_BUILD_TESTS=ON -DLIFTDYN_PYTHON=ON -DPython_EXECUTABLE=/usr/bin/python3)
targets=()
if [ "${1:-}" = --program ]; then
  shift
  configure=(-DCMAKE_BUILD_TYPE=Release -DLIFTDYN_BUILD_TESTS=OFF -DLIFTDYN_PYTHON=OFF)
  targets=(--target liftdyn_cli)
fi
if command -v ccache > /dev/null; then configure+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
run() {
  if [ -n "${LIFTDYN_BUILD_LOG:-}" ]; then
    if ! "$@" >> "$LIFTDYN_BUILD_LOG" 2>&1; then
      tail -n 40 "$LIFTDYN_BUILD_LOG" >&2
      echo "build.sh: '$*' failed; the whole log is $LIFTDYN_BUILD_LOG" >&2
      exit 1
    fi
  else
    "$@" >&2
  fi
}
if [ -n "${LIFTDYN_BUILD_LOG:-}" ]; then mkdir -p "$(dirname "$LIFTDYN_BUILD_LOG")" && : > "$LIFTDYN_BUILD_LOG"; fi
run cmake -S . -B "$dir" "${configure[@]}" "$@"
run cmake --build "$dir" -j2 "${targets[@]}"
