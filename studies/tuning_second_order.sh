#!/usr/bin/env bash
# Second-order Ipopt and gradient-based NLopt on tune_paper, both from ISRES's best point
# (GN_ISRES, 3000 evaluations, seed 1): writes results/tuning/equilibrium/tail_motion/second_order/ and its
# summary.md (results/tuning/README.md, "NLopt and Ipopt", "Second order and gradients").
# About 2 minutes of CPU on one core (8 minutes of wall time under a load of 4).
#   bash studies/tuning_second_order.sh [build/gts]
set -euo pipefail
GTS=${1:-build/gts}
OUT=results/tuning/equilibrium/tail_motion/second_order
source "$(dirname "$0")/tuning_tail_motion_common.sh"
ONE="--set solver.screen_points=0 --set solver.multistart=1"   # ISRES's best point alone
# 1. Ipopt, trust region, Hessian by central differences of the exact Lagrangian gradient.
run tune --solver ipopt --set solver.hessian=exact_fd $ONE --no-plots --out $OUT/ipopt_exact_fd
cpu ipopt_exact_fd
# 2. The same with L-BFGS (tune_paper.yaml's Hessian), for comparison.
run tune --solver ipopt $ONE --no-plots --out $OUT/ipopt_lbfgs; cpu ipopt_lbfgs
# 3. NLopt: GN_ISRES, then LD_SLSQP on the same smooth program from its best point, in the
#    same trust region (tune_paper.yaml's solver.trust_radius = 0.05) ...
run tune --set solver.local_algorithm=LD_SLSQP --no-plots --out $OUT/nlopt_slsqp; cpu nlopt_slsqp
# ... and in one solve on the whole box.
run tune --set solver.local_algorithm=LD_SLSQP --set solver.trust_radius=0 --no-plots \
    --out $OUT/nlopt_slsqp_plain; cpu nlopt_slsqp_plain
# 4. Is SLSQP's stopping point a KKT point? Ipopt (exact_fd, trust region, 150 iterations) from it.
run tune --solver ipopt --set solver.hessian=exact_fd $ONE --set solver.max_iter=150 \
    --set "design.initial=$(vars $OUT/nlopt_slsqp/report.json)" --no-plots \
    --out $OUT/ipopt_exact_fd_from_slsqp; cpu ipopt_exact_fd_from_slsqp
# 5. The table, with gts simulate of every design.yaml against its report.json.
/usr/bin/python3 studies/tuning_nlopt_ipopt_summary.py "$GTS" "$OUT" \
  "Ipopt, trust region, exact_fd Hessian, from ISRES's best=$OUT/ipopt_exact_fd" \
  "Ipopt, trust region, L-BFGS, from ISRES's best=$OUT/ipopt_lbfgs" \
  "NLopt GN_ISRES + LD_SLSQP (smooth program), trust region=$OUT/nlopt_slsqp" \
  "NLopt GN_ISRES + LD_SLSQP (smooth program), whole box=$OUT/nlopt_slsqp_plain" \
  "Ipopt exact_fd (trust region, 150 it) from row 3's design=$OUT/ipopt_exact_fd_from_slsqp" > "$OUT/summary.md"
echo "wrote $OUT/summary.md" >&2
