#!/usr/bin/env bash
# The main job: install, build, then check the seven bundled lifts of paper 1, Table 1.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/apps/liftdyn/liftdyn batch "$@"
