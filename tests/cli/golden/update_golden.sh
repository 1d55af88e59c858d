#!/usr/bin/env bash
# Rewrites tests/cli/golden/expected/*.out from the cases in commands.txt with the given liftdyn program.
# Usage: tests/cli/golden/update_golden.sh path/to/liftdyn   (only when an output changes on purpose)
set -euo pipefail
cli="$(realpath "${1:?usage: update_golden.sh path/to/liftdyn}")"
cd "$(dirname "$0")"
mkdir -p expected
while IFS='|' read -r name args; do
  name="${name// /}"
  [[ -z "${name}" || "${name}" == \#* ]] && continue
  # shellcheck disable=SC2086
  "${cli}" ${args} >"expected/${name}.out"
done <commands.txt
