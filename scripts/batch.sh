#!/usr/bin/env bash
# The main job: installs what the program needs (scripts/install-deps.sh program), builds the program
# alone (no tests, benchmarks, fuzzers or Python module) in build/, then checks the seven bundled lifts of
# paper 1, Table 1 (`liftdyn batch`; extra arguments go to it, e.g. --wide or --format csv).
# Quiet: one line per stage on stderr; the install and build logs are named when a stage fails.
# README.md states the measured time from a fresh clone.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
stage() { echo "batch.sh: $1 ($(( $(date +%s) - start )) s)" >&2; }
stage "installing the build packages"
bash scripts/install-deps.sh program
stage "building the program"
LIFTDYN_BUILD_LOG=build/batch-build.log bash scripts/build.sh --program
stage "running the batch"
./build/apps/liftdyn/liftdyn batch "$@"
