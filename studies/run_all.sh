#!/usr/bin/env bash
# make studies: every study behind results/ that the main job (make) does not run, writing
# the data that git does not keep (results/.gitignore). Needs the main job's results first.
# About 45 minutes of CPU on one core; STIFF_MONTE_CARLO=1 adds about 3 hours.
#   bash studies/run_all.sh [build/gts]
set -euo pipefail
GTS=${1:-build/gts}
bash studies/tuning_fronts.sh "$GTS"
bash studies/tuning_equilibrium.sh "$GTS"
bash studies/tuning_nlopt_ipopt.sh "$GTS"
bash studies/tuning_second_order.sh "$GTS"
bash studies/identification.sh "$GTS"
echo "studies done: see results/ (studies/README.md)" >&2
