#!/usr/bin/env bash
# The main job (make): each gts command once on its embedded default problem, writing
# results/ — about 30 s on 2 cores after the build. The studies behind the rest of
# results/ (the tuning fronts and headlines, the earlier tuning formulations, the
# identification studies) are make studies (studies/README.md). Commands not built into this
# binary are skipped with a note.
#   bash scripts/main-job.sh [build/gts]
set -euo pipefail
GTS=${1:-build/gts}
have() { "$GTS" "$1" --help >/dev/null 2>&1 || { echo "(gts $1: not built; skipped)" >&2; false; }; }
run() { echo "== gts $*" >&2; "$GTS" "$@"; }
SECONDS=0
run reproduce --out results/paper                                   # the paper's Figs 1-9
run simulate embedded:paper_fl_step_rho20 --out results/simulation/paper_fl_step_rho20
if have verify; then run verify --out results/verification; fi       # Theorems 1-4, (7), (8), ...
if have tune; then run tune --out results/tuning; fi                 # problems/tune_paper.yaml
if have identify; then run identify --out results/identification; fi # 30-seed synthetic study
echo "main job done in ${SECONDS} s: see results/ (start with results/paper/README.md)" >&2
