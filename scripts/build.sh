#!/usr/bin/env bash
# Configures and builds liftdyn in build/ (Release, two jobs) with the Python module for Debian's
# /usr/bin/python3 (the interpreter pybind11-dev, python3-numpy and python3-pytest serve), so ctest
# also runs the pytest suite. Extra arguments go to the configure step (e.g. -DLIFTDYN_PYTHON=OFF).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DLIFTDYN_PYTHON=ON -DPython_EXECUTABLE=/usr/bin/python3 "$@" >&2
cmake --build build -j2 >&2
