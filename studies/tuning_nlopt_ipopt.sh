#!/usr/bin/env bash
# NLopt against Ipopt (trust region, hybrid start) on tune_paper: writes
# results/tuning/equilibrium/tail_motion/nlopt_ipopt/ and its summary.md (results/tuning/README.md, "NLopt and Ipopt").
# Needs results/tuning/equilibrium/tail_motion/nlopt/report.json (the NLopt run of the tail_motion formulation, studies/tuning_equilibrium.sh step 3).
# About 2.5 minutes of CPU on one core.
#   bash studies/tuning_nlopt_ipopt.sh [build/gts]
set -euo pipefail
GTS=${1:-build/gts}
OUT=results/tuning/equilibrium/tail_motion/nlopt_ipopt
source "$(dirname "$0")/tuning_tail_motion_common.sh"
# 1. Ipopt on tune_paper.yaml as it stands: first start from NLopt's global stage (GN_ISRES,
#    3000 evaluations, seed 1), three from the Halton screening, each in a trust region.
run tune --solver ipopt --no-plots --out $OUT/ipopt_tr; cpu ipopt_tr
# 2. Ipopt (trust region) started at NLopt's design: is NLopt's design a local optimum?
run tune --solver ipopt --set solver.screen_points=0 --set solver.multistart=1 \
    --set solver.max_iter=1500 --set "design.initial=$(vars results/tuning/equilibrium/tail_motion/nlopt/report.json)" \
    --no-plots --out $OUT/ipopt_tr_from_nlopt; cpu ipopt_tr_from_nlopt
# 3. NLopt's local stage (LN_COBYLA with restarts) started at each Ipopt design.
run tune --set solver.global_max_evals=0 --set "design.initial=$(vars $OUT/ipopt_tr/report.json)" \
    --no-plots --out $OUT/nlopt_from_ipopt_tr; cpu nlopt_from_ipopt_tr
run tune --set solver.global_max_evals=0 \
    --set "design.initial=$(vars $OUT/ipopt_tr_from_nlopt/report.json)" \
    --no-plots --out $OUT/nlopt_from_ipopt_tr_from_nlopt; cpu nlopt_from_ipopt_tr_from_nlopt
# 4. The table (summary.md), with gts simulate of every written design.yaml against report.json.
/usr/bin/python3 studies/tuning_nlopt_ipopt_summary.py "$GTS" "$OUT" > "$OUT/summary.md"
echo "wrote $OUT/summary.md" >&2
