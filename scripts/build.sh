#!/usr/bin/env bash
# Configures and builds liftdyn (Release, two jobs) in build/, or in the directory given by
# LIFTDYN_BUILD_DIR, with the Python module for Debian's /usr/bin/python3 (the interpreter
# pybind11-dev, python3-numpy and python3-pytest serve), so ctest also runs the pytest suite. Extra
# arguments go to the configure step (e.g. -DLIFTDYN_PYTHON=OFF). Uses ccache when it is installed.
set -euo pipefail
cd "$(dirname "$0")/.."
dir="${LIFTDYN_BUILD_DIR:-build}"
launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DLIFTDYN_PYTHON=ON -DPython_EXECUTABLE=/usr/bin/python3 \
  "${launcher[@]}" "$@" >&2
cmake --build "$dir" -j2 >&2
