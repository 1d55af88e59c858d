#!/usr/bin/env bash
# Configures and builds liftdyn in build/ (Release, two jobs). Extra arguments go to the configure step.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@" >&2
cmake --build build -j2 >&2
