#!/usr/bin/env bash
# Regenerates results/tuning/ (see results/tuning/README.md): the finite-time tune_paper, its
# two fronts, the error over 10-1000 s of the named designs and their headlines; then every
# run of the equilibrium-set studies (results/tuning/equilibrium/README.md), the hunting check
# and their summary tables. About 25 minutes of CPU on one core.
#   bash scripts/tuning_results.sh [build/gts]          (EQUILIBRIUM=0: skip the equilibrium studies)
# (results/tuning/equilibrium/tail_motion/{nlopt_ipopt,second_order}: scripts/tuning_nlopt_ipopt.sh
#  and scripts/tuning_second_order.sh, the earlier formulation's solver studies.)
set -euo pipefail
GTS=${1:-build/gts}
TOP=results/tuning
run() { echo "== gts $*" >&2; "$GTS" "$@" || echo "(exit $?)" >&2; }
# A. The shipped problem: worst-case |r - y| over [4, 100] s from 8 starts (tune_paper.yaml).
run tune --out $TOP
# B. The two fronts: the equilibrium-set error against the rest time constant 1/rest_decay_rate
#    (tune_paper_equilibrium's spec, torque <= 0.15 N·m: "how accurate at rest, if you can wait
#    T seconds"), and the finite-time error against the torque peak (tune_paper's, the torque of
#    every start limited by each level).
run tune embedded:tune_paper_equilibrium --pareto --set pareto.metric=rest_time_constant --out $TOP/pareto_rest
run tune --pareto --set pareto.local_max_evals=300 --out $TOP/pareto_window
# C. The equilibrium optimum (168x below the paper at rest), the designs' error over 10-1000 s
#    from every start, and the headline table.
run tune embedded:tune_paper_equilibrium --out $TOP/equilibrium
#    The minimax objective leaves the error at 4 s and at rest equal; with the error at 100 s
#    added to it, the tune trades a little at 4 s for less at rest.
run tune --set "objective={window_error: 1, error_at: 1}" --set error_time=100 --no-plots --out $TOP/window_plus_rest
# The headlines read the margins design of equilibrium/margins: written after its run (below),
# or from the committed one when the equilibrium studies are skipped.
headlines() {
  /usr/bin/python3 scripts/tuning_error_vs_time.py "$GTS" $TOP $TOP/report.json \
    "paper=$TOP/report.json" "finite-time optimum=$TOP/report.json" "equilibrium optimum=$TOP/equilibrium/report.json" \
    "window + error at 100 s=$TOP/window_plus_rest/report.json" \
    "margins=$TOP/equilibrium/margins/report.json" > /dev/null
}
run verify --design $TOP/design.yaml --scenarios 1 --out $TOP/verify
if [ "${EQUILIBRIUM:-1}" = 0 ]; then headlines; exit 0; fi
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
design_of() {
  /usr/bin/python3 - "$1" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))["design"]
ps = []
for z in d["poles"]:
    if z["im"] > 0: ps.append("{re: %r, im: %r}" % (z["re"], z["im"]))
    elif z["im"] == 0: ps.append(repr(z["re"]))
print("%r|[%s]" % (d["rho"], ", ".join(ps)))
PY
}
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
/usr/bin/python3 scripts/tuning_hunting.py "$GTS" $OUT \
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
bash scripts/tuning_hunting_plot.sh "$GTS"
/usr/bin/python3 scripts/tuning_summary.py $OUT > $OUT/summary.md
echo "wrote $OUT/summary.md, $OUT/hunting.md, $OUT/hunting.png" >&2
headlines
echo "wrote $TOP/headlines.md, $TOP/error_vs_time.png" >&2
