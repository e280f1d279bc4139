#!/usr/bin/env bash
# The segment-length study of results/identification/README.md: the built-in identification
# study (30 sensor seeds) rerun with fixed multiple-shooting segment lengths and with the
# automatic rule, comparing the spread of the estimates with the robust and the model
# standard errors. Writes results/identification/segment_study/{<len>/monte_carlo.json,
# summary.md}. Usage: bash studies/identify_segment_study.sh [build/gts] [seeds]
set -euo pipefail
GTS=${1:-build/gts}
SEEDS=${2:-30}
OUT=results/identification/segment_study
mkdir -p "$OUT"
for len in 0.01 0.022 auto 0.1 0.2; do
  echo "== segment_time $len" >&2
  "$GTS" identify --set identify.segment_time=$len --set identify.synthetic.monte_carlo=$SEEDS \
    --out "$OUT/tmp_$len" --no-plots 2>/dev/null
  mkdir -p "$OUT/$len"
  cp "$OUT/tmp_$len/monte_carlo.json" "$OUT/$len/monte_carlo.json"
  cp "$OUT/tmp_$len/report.json" "$OUT/$len/report.json"
  rm -rf "$OUT/tmp_$len"
done
/usr/bin/python3 studies/identify_segment_summary.py "$OUT"
