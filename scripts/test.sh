#!/usr/bin/env bash
# Install, build and run the whole test suite (ctest) in the Release build, again in the sanitizer
# build (scripts/sanitize.sh), then run every fuzz harness for about a minute (scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
bash scripts/install-deps.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j2
echo "test.sh: release build and tests done after $(( $(date +%s) - start )) s" >&2
bash scripts/sanitize.sh
echo "test.sh: sanitizer build and tests done after $(( $(date +%s) - start )) s" >&2
bash scripts/fuzz.sh
echo "test.sh: fuzzing done, total $(( $(date +%s) - start )) s" >&2
