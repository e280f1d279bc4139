#!/usr/bin/env bash
# Regenerates results/tuning/ (see results/tuning/README.md): every tuning run of the README,
# the hunting check and the summary tables. About 8 minutes of CPU on one core.
#   bash scripts/tuning_results.sh [build/gts]
# (results/tuning/tail_motion/{nlopt_ipopt,second_order}: scripts/tuning_nlopt_ipopt.sh and
#  scripts/tuning_second_order.sh, the earlier formulation's solver studies.)
set -euo pipefail
GTS=${1:-build/gts}
OUT=results/tuning
run() { echo "== gts $*" >&2; "$GTS" "$@" || echo "(exit $?)" >&2; }
# 1. The acceptance tune (NLopt), the main job's run, and the same problem with Ipopt.
run tune --out $OUT
run tune --solver ipopt --out $OUT/ipopt
#    Ipopt with four starts (ISRES's best and three of the Halton screening).
run tune --solver ipopt --set solver.multistart=4 --no-plots --out $OUT/ipopt_multistart4
# 2. The no-hunting margin: contact_decay_rate >= 0.001 and >= 0 (Ipopt).
run tune --solver ipopt --set "constraints.contact_decay_rate={min: 0.001}" --no-plots --out $OUT/contact_0.001
run tune --solver ipopt --set "constraints.contact_decay_rate={min: 0}" --no-plots --out $OUT/contact_0
#    The edge of both rest conditions (NLopt): rest_decay_rate >= 0.001, contact_decay_rate >= 0,
#    in tune_paper's pole box; then rest_decay_rate >= 0.005, contact_decay_rate >= 0 in a wider
#    box (omega_n up to 20 rad/s, zeta in [0.05, 10]), with NLopt and with Ipopt (four starts and
#    5 ms samples of the torque and settling rows; with one start or 20 ms it reports 12.6x).
EDGE=(--set "constraints.rest_decay_rate={min: 0.001}" --set "constraints.contact_decay_rate={min: 0}")
run tune "${EDGE[@]}" --no-plots --out $OUT/edge
WIDE=(--set "design.poles=[{type: complex, omega_n: [0.5, 20], zeta: [0.05, 10]}, {type: complex, omega_n: [0.5, 20], zeta: [0.05, 10]}]"
      --set "constraints.rest_decay_rate={min: 0.005}" --set "constraints.contact_decay_rate={min: 0}")
run tune "${WIDE[@]}" --no-plots --out $OUT/edge_wide
run tune "${WIDE[@]}" --solver ipopt --set solver.multistart=4 --set solver.sample_dt=0.005 --no-plots --out $OUT/edge_wide_ipopt
# 3. The earlier formulation (sessions 2-3): tail_motion <= 1e-5 rad over the last 3 s instead
#    of contact_decay_rate, one COBYLA start, four Ipopt starts; and the bare spec of the issue
#    (neither rest condition).
TAIL=(--set constraints.contact_decay_rate=~ --set "constraints.tail_motion={max: 1.0e-5}"
      --set solver.local_starts=1 --set solver.multistart=4)
run tune "${TAIL[@]}" --no-plots --out $OUT/tail_motion/nlopt
run tune --set constraints.contact_decay_rate=~ --set constraints.rest_decay_rate=~ --no-plots --out $OUT/bare_spec
# 4. The paper's other design (rho = 2) on the same scenario.
run simulate embedded:paper_fl_step_rho2 --no-plots --out $OUT/paper_rho2
# 5. Pareto fronts, 15 torque-peak levels each: tune_paper's spec, and the same spec with the
#    rest reached within a 2 s time constant (rest_decay_rate >= 0.5 1/s).
run tune --pareto --out $OUT/pareto
run tune --pareto --set "constraints.rest_decay_rate={min: 0.5}" --out $OUT/pareto_rest_2s
# 6. Robust tune; its baseline is the nominal tune's design, so report.json compares the
#    robust and the nominal design scenario by scenario (wear, rigidity, initial state).
BASE=$(/usr/bin/python3 - "$OUT/report.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))["design"]
ps = []
for z in d["poles"]:
    if z["im"] > 0: ps.append("{re: %r, im: %r}" % (z["re"], z["im"]))
    elif z["im"] == 0: ps.append(repr(z["re"]))
print("%r|[%s]" % (d["rho"], ", ".join(ps)))
PY
)
run tune embedded:tune_robust --set "baseline.rho=${BASE%%|*}" --set "baseline.poles=${BASE#*|}" --out $OUT/robust
# 7. gts verify of the shipped design: the paper's claims for it, and claim 8.6 (at rest).
run verify --design $OUT/design.yaml --scenarios 1 --out $OUT/verify
# 8. Hunting check: gts verify --design's claim 8.6 (rest and contact decay rates, 1000 s runs
#    from 11 starts) for every design.
/usr/bin/python3 scripts/tuning_hunting.py "$GTS" $OUT \
  "tuned, NLopt=." "tuned, Ipopt=ipopt" "Ipopt, contact_decay_rate ≥ 0.001=contact_0.001" \
  "Ipopt, contact_decay_rate ≥ 0=contact_0" \
  "NLopt, rest_decay_rate ≥ 0.001, contact_decay_rate ≥ 0=edge" \
  "NLopt, wider box, rest_decay_rate ≥ 0.005, contact_decay_rate ≥ 0=edge_wide" \
  "Ipopt, wider box, rest_decay_rate ≥ 0.005, contact_decay_rate ≥ 0=edge_wide_ipopt" \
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
