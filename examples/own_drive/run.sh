#!/usr/bin/env bash
# The tutorial of README.md, "Tutorial: the backlash of your own drive", as one script: a
# drive's trace export (here a stand-in, stand_in_drive.py: the paper's plant in a drive's
# units) → log.csv (convert_log.py) → gts identify with known.yaml → what to read.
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

# 1. Convert the drive's export to gts' log (SI units, the four columns).
$PY "$HERE/convert_log.py" "$OUT/drive.csv" "$OUT/log.csv"

# 2. Identify the backlash; the rest of the plant from the datasheet (known.yaml).
"$GTS" identify --log "$OUT/log.csv" --plant "$HERE/known.yaml" \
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
