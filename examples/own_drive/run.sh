#!/usr/bin/env bash
# The tutorial of README.md, "Tutorial: the backlash of your own drive", as one script: a
# drive's trace export (here a stand-in, stand_in_drive.py: the paper's plant in a drive's
# units) → gts identify reading it through --column, with known.yaml → what to read.
# Usage: examples/own_drive/run.sh [OUT]   (GTS=path/to/gts; PLOTS=0: no plots, for CI)
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
GTS=${GTS:-build/gts}
OUT=${1:-results/own_drive}
PY=/usr/bin/python3
NOPLOTS=(); if [ "${PLOTS:-1}" = 0 ]; then NOPLOTS=(--no-plots); fi
mkdir -p "$OUT"

# 0. The stand-in for your drive: 20 s of PD on a sine through both flanks, exported as a
#    drive would (time in ms, current in A, encoders in counts). Skip this with your own log.
"$GTS" -q simulate embedded:identify_paper_pd_sine --log "$OUT/sim.csv" --no-plots --out "$OUT/stand_in"
$PY "$HERE/stand_in_drive.py" "$OUT/sim.csv" "$OUT/drive.csv"

# 1.+2. Identify the backlash straight from the drive's export: --column maps each log column
#    onto the export's name and unit (= identify.columns in a problem file; gts identify
#    --help): time in ms, the current in A times the torque constant K_t = 0.08 N·m/A, both
#    encoders in counts. The rest of the plant from the datasheet (known.yaml). (An export
#    that needs more than names and units, e.g. repeated samples dropped, goes through
#    convert_log.py to an SI log first.)
"$GTS" identify --log "$OUT/drive.csv" --plant "$HERE/known.yaml" \
  --column "t=Time [ms],unit=ms" --column "tau=Iq [A],unit=A,scale=0.08" \
  --column "theta_m=Motor encoder [cnt],unit=counts,counts_per_rev=65536" \
  --column "theta_l=Load encoder [cnt],unit=counts,counts_per_rev=262144" \
  --free k_l,k_r,alpha_l,alpha_r "${NOPLOTS[@]}" --out "$OUT/identify"

# 3. What to read: the estimates with their 95 % intervals and the fit %.
$PY - "$OUT/identify/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print("status:", r["status"])
for k, e in r["estimates"].items():
    lo, hi = e["ci95"]
    print(f"  {k:8s} {e['value']:.6g}   95 % CI [{lo:.6g}, {hi:.6g}]")
f = r["fit_percent"][0]
print(f"  fit %: theta_l {f['theta_l']:.2f}, theta_m {f['theta_m']:.2f}, theta {f['theta']:.2f}")
# The stand-in's truth (the paper's Table I); with your own log there is none to compare.
truth = {"k_l": 0.2, "k_r": 0.3, "alpha_l": 0.002, "alpha_r": 0.001}
assert r["status"] == "ok", r["status"]
for k, v in truth.items():
    err = abs(r["estimates"][k]["value"] - v) / v
    assert err < 0.01, f"{k} off the stand-in's truth by {100 * err:.2f} %"
assert f["theta"] > 99.0, f"fit % of theta {f['theta']:.2f}"
PY
