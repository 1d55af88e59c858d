#!/usr/bin/env bash
# Shows how the outputs of the cases in commands.txt differ from tests/cli/golden/expected/*.out, and
# with --write rewrites the files that differ beyond the tolerances (compare_golden.py,
# tolerances.txt). A file whose new output matches within them is kept as it is, so that rounding
# does not churn the 17-digit values; each rewritten file's diff is printed first.
# Usage: tests/cli/golden/update_golden.sh path/to/liftdyn [--write]
#   (only when an output changes on purpose; explain every diff in the commit message)
set -euo pipefail
cli="$(realpath "${1:?usage: update_golden.sh path/to/liftdyn [--write]}")"
write="${2:-}"
if [[ -n "${write}" && "${write}" != "--write" ]]; then
  echo "update_golden.sh: unknown option '${write}' (expected --write)" >&2
  exit 2
fi
cd "$(dirname "$0")"
mkdir -p expected
scratch="$(mktemp -d)"
trap 'rm -rf "${scratch}"' EXIT
changed=0
while IFS='|' read -r name args; do
  name="${name// /}"
  [[ -z "${name}" || "${name}" == \#* ]] && continue
  # shellcheck disable=SC2086
  "${cli}" ${args} >"${scratch}/${name}.out"
  target="expected/${name}.out"
  if [[ ! -f "${target}" ]]; then
    echo "== ${name}: new case"
    cat "${scratch}/${name}.out"
  elif python3 compare_golden.py "${target}" "${scratch}/${name}.out" >"${scratch}/${name}.report"; then
    continue  # equal within the tolerances: keep the committed file
  else
    echo "== ${name}: differs beyond the tolerances"
    cat "${scratch}/${name}.report"
    diff -u "${target}" "${scratch}/${name}.out" || true
  fi
  changed=$((changed + 1))
  [[ "${write}" == "--write" ]] && cp "${scratch}/${name}.out" "${target}"
done <commands.txt
if [[ "${changed}" -eq 0 ]]; then
  echo "every golden output matches within its tolerances; nothing to update"
elif [[ "${write}" == "--write" ]]; then
  echo "${changed} golden file(s) rewritten; explain each diff above in the commit message"
else
  echo "${changed} golden file(s) differ; rerun with --write to rewrite them"
fi
