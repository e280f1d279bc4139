#!/usr/bin/env bash
# The equilibrium-set studies of results/tuning/equilibrium/README.md (below its top level,
# which the main job writes): Ipopt and the pipelines' shortfalls, the margins designs, the
# earlier formulations, the paper's rho = 2 design, two fronts, the robust tunes, gts verify
# of two designs, the hunting check and the summary tables; then the headlines again (they
# read margins/). About 18 minutes of CPU on one core. Needs results/tuning/equilibrium/
# report.json (the main job: studies/tuning_equilibrium.sh).
#   bash studies/tuning_equilibrium.sh [build/gts]
set -euo pipefail
GTS=${1:-build/gts}
TOP=results/tuning
run() { echo "== gts $*" >&2; "$GTS" "$@" || echo "(exit $?)" >&2; }
OUT=$TOP/equilibrium
E=embedded:tune_paper_equilibrium
# 1. The equilibrium tune (NLopt; run in C above), the same problem with Ipopt; then
#    Ipopt with four starts, and the two ways the pipelines fell short before: NLopt without
#    the SLSQP polish (COBYLA alone, four starts, 3000 evaluations each) and Ipopt from ISRES's
#    best point (another KKT point).
run tune $E --solver ipopt --out $OUT/ipopt
run tune $E --solver ipopt --set solver.multistart=4 --no-plots --out $OUT/ipopt_multistart4
run tune $E --set solver.polish_algorithm=none --set solver.local_starts=4 --set solver.local_max_evals=3000 \
  --no-plots --out $OUT/no_polish
run tune $E --solver ipopt --set solver.ipopt_global=true --set solver.multistart=1 --no-plots --out $OUT/ipopt_from_isres
# 2. With margins (tune_paper_margins: every mode at rest decays at >= 0.01 1/s, narrower
#    pole box), NLopt and Ipopt; then the contact margin lowered to 0.001 and 0 (Ipopt), and
#    both rest conditions at their edge in that box (NLopt: rest >= 0.001, contact >= 0).
M=embedded:tune_paper_margins
run tune $M --out $OUT/margins
run tune $M --solver ipopt --no-plots --out $OUT/margins_ipopt
run tune $M --solver ipopt --set "constraints.contact_decay_rate={min: 0.001}" --no-plots --out $OUT/contact_0.001
run tune $M --solver ipopt --set "constraints.contact_decay_rate={min: 0}" --no-plots --out $OUT/contact_0
run tune $M --set "constraints.rest_decay_rate={min: 0.001}" --set "constraints.contact_decay_rate={min: 0}" \
  --no-plots --out $OUT/edge
# 3. The earlier formulation (sessions 2-3, the narrower box): tail_motion <= 1e-5 rad over the
#    last 3 s instead of contact_decay_rate, one COBYLA start, four Ipopt starts; and the bare
#    spec of the issue (neither rest condition).
TAIL=(--set constraints.contact_decay_rate=~ --set "constraints.tail_motion={max: 1.0e-5}"
      --set solver.local_starts=1 --set solver.multistart=4)
# (tail_motion/nlopt is kept as the session 2-3 code wrote it: with today's exact settling time
#  and midpoint torque COBYLA's path from the same start ends elsewhere, near the paper's design
#  (1.2x, session 7). TAIL_MOTION=1 reruns it.)
if [ "${TAIL_MOTION:-0}" = 1 ]; then run tune $M "${TAIL[@]}" --no-plots --out $OUT/tail_motion/nlopt; fi
run tune $M --set constraints.contact_decay_rate=~ --set constraints.rest_decay_rate=~ --no-plots --out $OUT/bare_spec
# 4. The paper's other design (rho = 2) on the same scenario.
run simulate embedded:paper_fl_step_rho2 --no-plots --out $OUT/paper_rho2
# 5. Pareto fronts, 15 torque-peak levels each: tune_paper's spec, and the same spec with the
#    rest reached within a 2 s time constant (rest_decay_rate >= 0.5 1/s).
run tune $E --pareto --out $OUT/pareto
run tune $E --pareto --set "constraints.rest_decay_rate={min: 0.5}" --out $OUT/pareto_rest_2s
# 6. Robust tune (tune_paper_margins' spec, worst case over the scenarios); its baseline is
#    the nominal tune of the same spec (margins/), so report.json compares the robust and the
#    nominal design scenario by scenario (wear, rigidity, initial state).
# design_of REPORT: "rho|[poles]" of a report's design, for baseline.rho and baseline.poles.
design_of() { /usr/bin/python3 studies/design_of.py "$1"; }
BASE=$(design_of $OUT/margins/report.json)
run tune embedded:tune_robust --set "baseline.rho=${BASE%%|*}" --set "baseline.poles=${BASE#*|}" --out $OUT/robust
#    The same robust tune against the shipped tune_paper design (no margins) under wear.
SHIP=$(design_of $OUT/report.json)
run tune embedded:tune_robust --set "baseline.rho=${SHIP%%|*}" --set "baseline.poles=${SHIP#*|}" --no-plots \
  --out $OUT/robust_vs_shipped
# 7. gts verify of the shipped design and of the margins design: the paper's claims for it,
#    and claim 8.6 (at rest; the slowest contact mode against the contact stiffness).
run verify --design $OUT/design.yaml --scenarios 1 --out $OUT/verify
run verify --design $OUT/margins/design.yaml --scenarios 1 --out $OUT/margins/verify
# 8. Hunting check: gts verify --design's claim 8.6 (rest and contact decay rates, 1000 s runs
#    from 11 starts) for every design.
/usr/bin/python3 studies/tuning_hunting.py "$GTS" $OUT \
  "tuned, NLopt (tune_paper_equilibrium)=." "tuned, Ipopt (tune_paper_equilibrium)=ipopt" \
  "COBYLA without the polish (tune_paper_equilibrium)=no_polish" "Ipopt from ISRES's best (tune_paper_equilibrium)=ipopt_from_isres" \
  "margins, NLopt (tune_paper_margins)=margins" "margins, Ipopt (tune_paper_margins)=margins_ipopt" \
  "margins, contact_decay_rate ≥ 0.001, Ipopt=contact_0.001" "margins, contact_decay_rate ≥ 0, Ipopt=contact_0" \
  "margins box, rest_decay_rate ≥ 0.001, contact_decay_rate ≥ 0, NLopt=edge" \
  "robust (tune_robust)=robust" \
  "tail_motion formulation, NLopt=tail_motion/nlopt" \
  "tail_motion formulation, Ipopt pipeline=tail_motion/nlopt_ipopt/ipopt_tr" \
  "tail_motion formulation, Ipopt from NLopt's design=tail_motion/nlopt_ipopt/ipopt_tr_from_nlopt" \
  "tail_motion formulation, ISRES + SLSQP=tail_motion/second_order/nlopt_slsqp" \
  "tail_motion formulation, Ipopt L-BFGS from ISRES=tail_motion/second_order/ipopt_lbfgs" \
  "tail_motion formulation, Ipopt exact_fd=tail_motion/second_order/ipopt_exact_fd" \
  "bare spec, NLopt=bare_spec" > $OUT/hunting.md
bash studies/tuning_hunting_plot.sh "$GTS"
/usr/bin/python3 studies/tuning_summary.py $OUT > $OUT/summary.md
echo "wrote $OUT/summary.md, $OUT/hunting.md, $OUT/hunting.png" >&2
bash studies/tuning_headlines.sh "$GTS"
