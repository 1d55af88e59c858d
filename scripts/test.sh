#!/usr/bin/env bash
# Install, build and run the whole test suite (ctest) in the Release build, then the suite again in the
# ASan + UBSan build (scripts/sanitize.sh) and every fuzz harness for a minute (scripts/fuzz.sh).
# LIFTDYN_EXTENDED_CHECKS=0 stops after the Release suite (a quick local run); docs/reliability.md has
# the measured times.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
bash scripts/install-deps.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j2
echo "test.sh: release build and tests done after $(( $(date +%s) - start )) s" >&2
if [ "${LIFTDYN_EXTENDED_CHECKS:-1}" != 0 ]; then
  bash scripts/sanitize.sh
  echo "test.sh: sanitizer build and tests done after $(( $(date +%s) - start )) s" >&2
  bash scripts/fuzz.sh
  echo "test.sh: fuzzing done, total $(( $(date +%s) - start )) s" >&2
fi
