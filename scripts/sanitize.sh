#!/usr/bin/env bash
# Builds liftdyn with AddressSanitizer and UndefinedBehaviorSanitizer (-DLIFTDYN_SANITIZE=ON, every
# report fatal) in build-sanitize/ and runs the whole test suite there. Optimised (RelWithDebInfo) so
# that the time-domain tests stay fast; docs/reliability.md lists what runs lighter under sanitizers.
set -euo pipefail
cd "$(dirname "$0")/.."
LIFTDYN_BUILD_DIR=build-sanitize bash scripts/build.sh -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLIFTDYN_SANITIZE=ON \
  -DLIFTDYN_PYTHON=OFF
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
ctest --test-dir build-sanitize --output-on-failure -j2
