#!/usr/bin/env bash
# The main job: runs each gts command on its embedded default problem, writing results/.
# Commands not built into this binary are skipped with a note.
set -euo pipefail
GTS=${1:-build/gts}
have() { "$GTS" "$1" --help >/dev/null 2>&1; }
run() { echo "== gts $*" >&2; "$GTS" "$@"; }
run reproduce --out results/paper
if have verify; then run verify --out results/verification; fi
# tuning: the shipped problem, its fronts and headlines (~7 min); the earlier equilibrium-set
# studies (results/tuning/equilibrium/, ~18 min more) and the rest: make studies.
if have tune; then bash scripts/tuning_results.sh "$GTS"; fi
if have identify; then run identify --out results/identification; fi
echo "main job done: see results/" >&2
