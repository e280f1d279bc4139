#!/usr/bin/env bash
# The identification studies of results/identification/README.md (the main job writes that
# folder's top level): the stiff gear (hard model; the smooth model before), its bias checks,
# the drive parameters free, the speeds study and the segment-length study. About 20 minutes
# of CPU on one core; with STIFF_MONTE_CARLO=1 also the stiff gear's three Monte Carlo
# studies (30 seeds each, about 45-60 minutes each).
#   bash studies/identification.sh [build/gts]
set -euo pipefail
GTS=$(realpath "${1:-build/gts}")
R=results/identification
run() { echo "== gts $*" >&2; "$GTS" "$@" || echo "(exit $?)" >&2; }
# The stiff gear: the hard model from factor-2 guesses; before, the smooth model.
run identify $R/stiff/problem_events_factor2.yaml --out $R/stiff/events_factor2
run identify $R/stiff/problem_factor2.yaml --out $R/stiff/factor2
run identify $R/stiff/problem_truth_start.yaml --out $R/stiff/truth_start
# Its bias checks (noise-free and quantised logs), from their folder as their README says.
(cd $R/stiff/bias_checks && for f in noise_free_linear noise_free_cubic quantised_noise_free_linear; do
   run identify id_$f.yaml --out $f --no-plots; done)
# The drive parameters free.
run identify $R/drive/problem.yaml --out $R/drive/run
# Speeds fitted or not, measured (1e-4 rad/s) or exact.
for U in false omega_l true; do
  run identify $R/speeds/problem.yaml --set identify.use_speeds=$U --out $R/speeds/$U
done
for U in omega_l true; do
  run identify $R/speeds/problem.yaml --set identify.use_speeds=$U \
    --set identify.synthetic.problem=experiment_exact.yaml --out $R/speeds/exact_$U
done
# The segment length.
bash studies/identify_segment_study.sh "$GTS"
if [ "${STIFF_MONTE_CARLO:-0}" = 1 ]; then
  bash studies/identify_stiff_monte_carlo.sh "$GTS" 30
  OUT=$R/stiff/monte_carlo_clusters25 SETS="--set identify.cluster_segments=25" \
    bash studies/identify_stiff_monte_carlo.sh "$GTS" 30
  OUT=$R/stiff/monte_carlo_zero_phase PHASE=zero bash studies/identify_stiff_monte_carlo.sh "$GTS" 30
fi
# Quantisation-aware intervals (covariance: bootstrap, issue 16 item 6): three 30-seed Monte
# Carlo runs, each with its summary table (≈ 13 min on two cores).
if [ "${BOOTSTRAP_MONTE_CARLO:-0}" = 1 ]; then
  for c in coarse realistic stiff; do
    run identify $R/bootstrap/${c}_problem.yaml --out $R/bootstrap/$c --no-plots
    /usr/bin/python3 studies/identify_bootstrap_summary.py $R/bootstrap/$c
  done
fi
