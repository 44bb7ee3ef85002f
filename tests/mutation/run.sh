#!/usr/bin/env bash
# Mutation testing of model/ with mutmut 2 (issue 9); not part of CI.  Needs `pip install -e '.[mutation]'`.
#
#   tests/mutation/run.sh [MODULE ...]     e.g. tests/mutation/run.sh coupling relay
#
# Without arguments it mutates the modules of [tool.mutmut] paths_to_mutate in pyproject.toml.  mutmut
# edits the files on disk one mutant at a time (numba recompiles each, 10-40 s), so it runs in a copy of
# the work tree in a temporary folder, never here; the runner there is the fast test selection of
# [tool.mutmut] runner, the mutated module's own test file first (mutmut_config.py).  Prints the
# surviving mutants' diffs and keeps the copy (`mutmut results`, `mutmut show ID` there); exits 1 if
# any mutant survived.  On a shared machine run it under `nice -n 19`.
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d -t mutation.XXXXXX)
# Tracked and new files, so uncommitted tests count; no caches or build products.
git -C "$repo" ls-files -z --cached --others --exclude-standard | tar -C "$repo" --null -T - -cf - | tar -C "$work" -xf -
cp "$repo/tests/mutation/mutmut_config.py" "$work/"
cd "$work"
args=()
if (($#)); then
    paths=$(printf 'model/%s.py,' "$@")
    args+=(--paths-to-mutate "${paths%,}")
fi
status=0
python3 -m mutmut run --simple-output --no-progress "${args[@]}" || status=$?
python3 -m mutmut results
for id in $(python3 -m mutmut result-ids survived); do
    python3 -m mutmut show "$id"
done
echo "mutation copy kept in $work"
# mutmut's exit status is a bit field; 2 means a mutant survived (4 timed out, 8 was suspicious).
exit $((status & 2 ? 1 : 0))
