#!/usr/bin/env bash
# From a drive log to a verified design, end to end (README, "From a log to a verified design"):
#   1. a log of the axis (here: simulated, the paper's plant under PD with a sine reference,
#      the acceptance encoders and 1 % torque noise — replace it by your drive's log: columns
#      t, tau, theta_m, theta_l in SI units);
#   2. gts identify: the backlash (k_l, k_r, alpha_l, alpha_r) with the drive's datasheet values
#      known (known.yaml), guesses a factor 2 off → identified.yaml, report.json;
#   3. gts tune: the law's plant from identified.yaml (--plant), robust against plants on the
#      95 % boundary of the identification's confidence region (robust.from_identification)
#      → design.yaml;
#   4. gts verify --design: the design against the paper's bounds and claim 8.6 (comes to rest).
# Usage: examples/workflow/run.sh [OUT]   (GTS=path/to/gts; QUICK=1: small budgets, for CI)
set -euo pipefail
GTS=${GTS:-build/gts}
OUT=${1:-results/workflow}
QUICK=${QUICK:-0}
mkdir -p "$OUT"

# 1. The log.
"$GTS" simulate embedded:identify_paper_pd_sine --log "$OUT/log.csv" --no-plots --out "$OUT/experiment"

# 2. Identify the backlash. known.yaml: what the datasheet gives (inertias, friction, ratio)
#    and guesses for the gear (a factor 2 off).
cat > "$OUT/known.yaml" <<'YAML'
plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.4, k_r: 0.15, alpha_l: 0.004, alpha_r: 0.0005}
YAML
"$GTS" identify --log "$OUT/log.csv" --plant "$OUT/known.yaml" --free k_l,k_r,alpha_l,alpha_r \
  --no-plots --out "$OUT/identify"

# 3. Tune for the identified axis, robust over its 95 % region (4 plants + the identified one).
TUNE_SETS=(--set robust.from_identification="$OUT/identify/report.json" --set robust.scenarios=4)
if [ "$QUICK" = 1 ]; then
  # CI: from the paper's design (design.initial), a short local search only.
  TUNE_SETS+=(--set solver.screen_points=0 --set solver.global_max_evals=0 --set solver.local_starts=1
              --set solver.local_max_evals=100)
fi
# Exit 3 is a valid result (status not_converged: the budget ran out, the best design is kept);
# QUICK's budget is meant to run out. The check below reads the status.
rc=0
"$GTS" tune --plant "$OUT/identify/identified.yaml" "${TUNE_SETS[@]}" --no-plots --out "$OUT/tune" || rc=$?
if [ "$rc" != 0 ] && [ "$rc" != 3 ]; then exit "$rc"; fi

# 4. Verify the design (Theorem 4's corrected bound, claim 8.6: at rest from 11 starts).
VERIFY_SETS=()
if [ "$QUICK" = 1 ]; then VERIFY_SETS=(--scenarios 2); fi
"$GTS" verify --design "$OUT/tune/design.yaml" "${VERIFY_SETS[@]}" --no-plots --out "$OUT/verify"

# What a user reads: the identified gear, the design, its verdicts.
/usr/bin/python3 - "$OUT" "$QUICK" <<'PY'
import json, sys
out = sys.argv[1]
ident = json.load(open(f"{out}/identify/report.json"))
tune = json.load(open(f"{out}/tune/report.json"))
ver = json.load(open(f"{out}/verify/verification.json"))
truth = {"k_l": 0.2, "k_r": 0.3, "alpha_l": 0.002, "alpha_r": 0.001}   # the simulated axis
for k, v in ident["estimates"].items():
    err = abs(v["value"] - truth[k]) / truth[k]
    print(f"identified {k} = {v['value']:.6g} ± {v['std']:.2g} (truth {truth[k]}, {100 * err:.2f} %)")
    assert err < 0.01, f"{k} off by {100 * err:.2f} %"
assert ident["status"] == "ok", ident["status"]
print(f"tuned over {len(tune['tuned']['scenarios'])} scenarios: window error {tune['objective']:.4g} rad "
      f"(paper's design {tune['baseline']['objective']:.4g}), status {tune['status']}")
quick = len(sys.argv) > 2 and sys.argv[2] == "1"
assert tune["status"] == "ok" or (quick and tune["status"] == "not_converged"), tune["status"]
assert tune["tuned"]["feasible"], "the tuned design misses a constraint"
assert tune["objective"] < tune["baseline"]["objective"], "no better than the paper's design"
assert len(tune["tuned"]["scenarios"]) == 5 * 8
print("verify:", ver["status"])
PY
