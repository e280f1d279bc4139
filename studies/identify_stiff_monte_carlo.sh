#!/usr/bin/env bash
# Monte Carlo of the stiff-gear identification (results/identification/README.md, the stiff
# gear): results/identification/stiff/problem_events_factor2.yaml (factor-2 guesses,
# model: hard_events) refitted on logs of the same trajectory with sensor seeds 1..N, one
# `gts identify` per seed (so a partial run is usable), then a summary: bias, spread over
# seeds against the mean robust / model std, 95 % coverage, largest error.
# Writes results/identification/stiff/monte_carlo/{seed_<s>.json,summary.json,summary.md}.
# Usage: bash studies/identify_stiff_monte_carlo.sh [build/gts] [seeds] [first seed]
#   OUT=<folder> (default results/identification/stiff/monte_carlo) and
#   SETS="--set identify.<key>=<value> ..." (overrides passed to every gts identify).
#   PHASE=zero: every seed's encoder grid through angle 0 (the first, biased study, monte_carlo_zero_phase).
set -euo pipefail
GTS=${1:-build/gts}
SEEDS=${2:-30}
FIRST=${3:-1}
OUT=${OUT:-results/identification/stiff/monte_carlo}
SETS=${SETS:-}
PHASE=${PHASE:-random}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
mkdir -p "$OUT"
for ((s = FIRST; s < FIRST + SEEDS; ++s)); do
  sed -e "s/^  seed: .*/  seed: $s/" -e "s/encoder_phase: random/encoder_phase: $PHASE/" \
    problems/identify_stiff_gear_pd_fast_sine.yaml >"$TMP/sim_$s.yaml"
  sed "s#problem: ../../../problems/identify_stiff_gear_pd_fast_sine.yaml#problem: $TMP/sim_$s.yaml#" \
    results/identification/stiff/problem_events_factor2.yaml >"$TMP/id_$s.yaml"
  echo "== seed $s" >&2
  "$GTS" identify "$TMP/id_$s.yaml" $SETS --out "$TMP/out_$s" --no-plots 2>/dev/null || true
  cp "$TMP/out_$s/report.json" "$OUT/seed_$s.json"
done
/usr/bin/python3 studies/identify_stiff_summary.py "$OUT"
