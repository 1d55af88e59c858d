#!/usr/bin/env bash
# Installs, builds and passes the test suite.
#   test.sh              the complete Release suite (ctest: the C++ tests, the CLI golden outputs, the hostile
#                        inputs, the documented snippets, the packaging consumers, MPI and pytest)
#   test.sh --extended   the same, then the whole suite again under ASan + UBSan (scripts/sanitize.sh) and every
#                        libFuzzer harness for a minute (scripts/fuzz.sh); .ci/run calls this form
# Prints the time of each stage; README.md states the measured totals.
set -euo pipefail
cd "$(dirname "$0")/.."
extended=0
case "${1:-}" in
  "") ;;
  --extended) extended=1 ;;
  *) echo "test.sh: unknown option '$1' (none, or --extended)" >&2; exit 2 ;;
esac
start=$(date +%s)
stage() { echo "test.sh: $1 after $(( $(date +%s) - start )) s" >&2; }
if [ $extended = 1 ]; then bash scripts/install-deps.sh extended; else bash scripts/install-deps.sh test; fi
stage "packages present"
bash scripts/build.sh
stage "release build done"
ctest --test-dir build --output-on-failure -j2
stage "release suite passed"
if [ $extended = 1 ]; then
  bash scripts/sanitize.sh
  stage "sanitizer suite passed"
  LIFTDYN_FUZZ_BUILD_DIR=build-sanitize bash scripts/fuzz.sh
  stage "fuzzing done"
fi
