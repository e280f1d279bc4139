#!/usr/bin/env bash
# results/tuning/headlines.md and error_vs_time.png: the error over 10-1000 s of the named
# designs from every start of tune_paper (studies/tuning_error_vs_time.py). Reads the margins
# design of results/tuning/equilibrium/margins/ (committed; studies/tuning_equilibrium.sh
# rewrites it and then reruns this script).
#   bash studies/tuning_headlines.sh [build/gts]
set -euo pipefail
GTS=${1:-build/gts}
TOP=results/tuning
/usr/bin/python3 studies/tuning_error_vs_time.py "$GTS" $TOP $TOP/report.json \
  "paper=$TOP/report.json" "finite-time optimum=$TOP/report.json" "equilibrium optimum=$TOP/equilibrium/report.json" \
  "window + error at 100 s=$TOP/window_plus_rest/report.json" \
  "margins=$TOP/equilibrium/margins/report.json" > /dev/null
echo "wrote $TOP/headlines.md, $TOP/error_vs_time.png" >&2
