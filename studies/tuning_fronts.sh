#!/usr/bin/env bash
# The tuning studies on top of the main job's `gts tune` (results/tuning/, see its README):
# the two fronts, the equilibrium optimum, window + error at 100 s, gts verify of the shipped
# design, and the headlines (error over 10-1000 s of the named designs). About 1 minute of
# CPU on one core. Needs the main job's results/tuning/report.json and design.yaml (make).
# The earlier equilibrium-set studies (results/tuning/equilibrium/ below its top level):
# bash studies/tuning_equilibrium.sh. Both: make studies.
#   bash studies/tuning_fronts.sh [build/gts]
set -euo pipefail
GTS=${1:-build/gts}
TOP=results/tuning
run() { echo "== gts $*" >&2; "$GTS" "$@" || echo "(exit $?)" >&2; }
if [ ! -f $TOP/design.yaml ]; then
  echo "studies/tuning_fronts.sh: $TOP/design.yaml missing: run the main job first (make)" >&2
  exit 2
fi
# A. The two fronts: the equilibrium-set error against the rest time constant 1/rest_decay_rate
#    (tune_paper_equilibrium's spec, torque <= 0.15 N·m: "how accurate at rest, if you can wait
#    T seconds"), and the finite-time error against the torque peak (tune_paper's, the torque of
#    every start limited by each level).
run tune embedded:tune_paper_equilibrium --pareto --set pareto.metric=rest_time_constant --out $TOP/pareto_rest
run tune --pareto --set pareto.local_max_evals=300 --out $TOP/pareto_window
# B. The equilibrium optimum (168x below the paper at rest), the designs' error over 10-1000 s
#    from every start, and the headline table.
run tune embedded:tune_paper_equilibrium --out $TOP/equilibrium
#    The minimax objective leaves the error at 4 s and at rest equal; with the error at 100 s
#    added to it, the tune trades a little at 4 s for less at rest.
run tune --set "objective={window_error: 1, error_at: 1}" --set error_time=100 --no-plots --out $TOP/window_plus_rest
run verify --design $TOP/design.yaml --scenarios 1 --out $TOP/verify
bash studies/tuning_headlines.sh "$GTS"
