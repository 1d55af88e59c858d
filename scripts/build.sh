#!/usr/bin/env bash
# Configures and builds liftdyn (Release, two jobs) in build/, or in the directory given by
# LIFTDYN_BUILD_DIR. Extra arguments go to the configure step. Uses ccache when it is installed.
set -euo pipefail
cd "$(dirname "$0")/.."
dir="${LIFTDYN_BUILD_DIR:-build}"
launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" "$@" >&2
cmake --build "$dir" -j2 >&2
