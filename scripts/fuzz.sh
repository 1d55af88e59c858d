#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz/ with clang (ASan + UBSan + libFuzzer) in build-fuzz/
# (or in the tree LIFTDYN_FUZZ_BUILD_DIR names) and runs each for LIFTDYN_FUZZ_SECONDS (default 40: five harnesses in about the time three took at 60)
# from its seed corpus tests/fuzz/corpus/<name>/.
# Fails on a crash, a sanitizer report, a leak, an uncaught exception (abort), a hang (an input taking
# more than 25 s) or running out of memory (2 GB). Prints executions and corpus size per harness.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${LIFTDYN_FUZZ_SECONDS:-40}"
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
# LIFTDYN_FUZZ_BUILD_DIR names a tree already configured with -DLIFTDYN_FUZZ=ON (scripts/sanitize.sh's):
# only the harnesses are built there. Otherwise build-fuzz/ is configured for them alone.
build="${LIFTDYN_FUZZ_BUILD_DIR:-build-fuzz}"
if ! grep -qs '^LIFTDYN_FUZZ:BOOL=ON$' "$build/CMakeCache.txt"; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 -DLIFTDYN_FUZZ=ON \
    -DLIFTDYN_BUILD_TESTS=OFF "${launcher[@]}" >&2
fi
cmake --build "$build" -j2 --target lift_data_fuzz cli_fuzz pendulum_fuzz uncertainty_spec_fuzz length_profile_fuzz >&2
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
status=0
for harness in lift_data cli pendulum uncertainty_spec length_profile; do
  work="$build/corpus/$harness"
  rm -rf "$work" && mkdir -p "$work"
  log="$build/$harness.log"
  extra=()
  [ "$harness" = cli ] && extra=(-close_fd_mask=2)  # the program's own error lines
  if "$build/tests/fuzz/${harness}_fuzz" "$work" "tests/fuzz/corpus/$harness" -max_total_time="$seconds" \
      -timeout=25 -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1 -artifact_prefix="$build/" "${extra[@]}" \
      > "$log" 2>&1; then
    verdict=ok
  else
    verdict=FAILED
    status=1
    tail -n 40 "$log" >&2
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  echo "fuzz $harness: $verdict, ${seconds} s, $runs executions, corpus $(ls "$work" | wc -l) new + \
$(ls "tests/fuzz/corpus/$harness" | wc -l) seed inputs"
done
exit $status
