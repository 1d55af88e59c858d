#!/usr/bin/env bash
# Builds liftdyn with AddressSanitizer and UndefinedBehaviorSanitizer (-DLIFTDYN_SANITIZE=ON, every
# report fatal) in build-sanitize/ and runs the whole test suite there. Optimised (RelWithDebInfo, line
# tables only: the reports still name file and line) so that the time-domain tests stay fast;
# docs/reliability.md lists what runs lighter under sanitizers.
# Built with clang-14 and -DLIFTDYN_FUZZ=ON, so the same tree also holds the libFuzzer harnesses and
# scripts/fuzz.sh (LIFTDYN_FUZZ_BUILD_DIR=build-sanitize, as scripts/test.sh --extended runs it) builds
# only them instead of compiling the library a third time. The coverage instrumentation this adds to
# the library (-fsanitize=fuzzer-no-link) costs the tests some speed, not their results.
set -euo pipefail
cd "$(dirname "$0")/.."
LIFTDYN_BUILD_DIR=build-sanitize bash scripts/build.sh -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG" -DCMAKE_CXX_COMPILER=clang++-14 \
  -DLIFTDYN_SANITIZE=ON -DLIFTDYN_FUZZ=ON -DLIFTDYN_PYTHON=OFF
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
ctest --test-dir build-sanitize --output-on-failure -j2
