#!/usr/bin/env bash
# Regenerates results/tuning/ (see results/tuning/README.md): every tuning run of the README
# and the summary tables. About 9 minutes of CPU on one core.
#   bash scripts/tuning_results.sh [build/gts]
set -euo pipefail
GTS=${1:-build/gts}
OUT=results/tuning
run() { echo "== gts $*" >&2; "$GTS" "$@" || echo "(exit $?)" >&2; }
# 1. The acceptance tune (NLopt), the main job's run.
run tune --out $OUT
# 2. The same problem with Ipopt (starts from a 1000-point Halton screening, tune_paper.yaml),
#    with the adaptive barrier update, and - a diagnostic, not an agreement - started at
#    NLopt's design (does Ipopt stay at that optimum?).
#    These three are Ipopt's plain mode (one solve per start on the whole box), the
#    tune_paper.yaml of before the trust region; the trust-region runs are step 7.
PLAIN="--set solver.trust_radius=0 --set solver.ipopt_global=false --set solver.mu_init=1e-4 --set solver.max_iter=150"
run tune --solver ipopt $PLAIN --out $OUT/ipopt
run tune --solver ipopt $PLAIN --set solver.mu_strategy=adaptive --out $OUT/ipopt_adaptive
NLOPT_X=$(/usr/bin/python3 - "$OUT/report.json" <<'PY'
import json, sys
print("[%s]" % ", ".join(repr(v["value"]) for v in json.load(open(sys.argv[1]))["design"]["variables"]))
PY
)
run tune --solver ipopt $PLAIN --set solver.screen_points=0 --set solver.multistart=1 \
    --set "design.initial=$NLOPT_X" --out $OUT/ipopt_from_nlopt
# 3. Without the two rest conditions' simulated half (tail_motion): both solvers. The designs
#    hunt (limit cycle), which is why tune_paper requires tail_motion.
run tune --set constraints.tail_motion=~ --out $OUT/no_tail_nlopt
run tune --set constraints.tail_motion=~ --solver ipopt $PLAIN --out $OUT/no_tail_ipopt
#    ... and without either rest condition: the bare spec of the issue.
run tune --set constraints.tail_motion=~ --set constraints.rest_decay_rate=~ --out $OUT/bare_spec
# 4. The paper's other design (rho = 2) on the same scenario.
run simulate embedded:paper_fl_step_rho2 --no-plots --out $OUT/paper_rho2
# 5. Pareto fronts, 15 torque-peak levels each: tune_paper's spec, and the same spec with the
#    rest reached within a 2 s time constant (rest_decay_rate >= 0.5 1/s), where the torque
#    limit binds.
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
# 7. NLopt against Ipopt in a trust region (tune_paper.yaml's Ipopt mode): nlopt_ipopt/.
bash scripts/tuning_nlopt_ipopt.sh "$GTS"
/usr/bin/python3 scripts/tuning_summary.py $OUT > $OUT/summary.md
echo "wrote $OUT/summary.md" >&2
