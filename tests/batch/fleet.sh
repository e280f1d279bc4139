#!/usr/bin/env bash
# gts batch on a small fleet (issue 15 goal 7; ctest batch_fleet and batch_fleet_mpi): eight
# synthetic axes of the paper's plant whose gear has worn differently (the gaps alpha_l,
# alpha_r grow by 0-105 %, the flanks soften by 0-14 %), each with its own sensor noise.
#   1. one batch of simulate jobs writes the eight logs (the manifest's relative paths);
#   2. one batch of identify jobs fits them, serially (--workers 1) and with --workers 2 —
#      and, with MPI=1, again under `mpirun -np 2`;
#   3. checks: every job exits 0, each axis' gap and stiffnesses within 1 % of its truth,
#      and identified.yaml byte-identical between the serial run and each parallel one.
# Usage: tests/batch/fleet.sh GTS OUT [MPI=1]
set -euo pipefail
GTS=$(realpath "$1")
OUT=$2
MPI=${3:-0}
rm -rf "$OUT" && mkdir -p "$OUT/logs"
cd "$OUT"
N=8
{
  echo "name: fleet_logs"
  echo "out: sim"
  echo "defaults: {simulate: [embedded:identify_paper_pd_sine, --no-plots]}"
  echo "jobs:"
  for i in $(seq 1 $N); do
    w=$(echo "1 + 0.15 * ($i - 1)" | bc -l)
    s=$(echo "1 / (1 + 0.02 * ($i - 1))" | bc -l)
    printf '  - {name: axis_%d, command: simulate, args: [--log, logs/axis_%d.csv, ' "$i" "$i"
    printf -- '--set, "plant.alpha_l=%.6g", --set, "plant.alpha_r=%.6g", ' "$(echo "0.002 * $w" | bc -l)" "$(echo "0.001 * $w" | bc -l)"
    printf -- '--set, "plant.k_l=%.6g", --set, "plant.k_r=%.6g", --set, sensor.seed=%d]}\n' "$(echo "0.2 * $s" | bc -l)" "$(echo "0.3 * $s" | bc -l)" "$i"
  done
} > logs.yaml
"$GTS" -q batch logs.yaml --workers 2
cat > known.yaml <<'YAML'
plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.4, k_r: 0.15, alpha_l: 0.004, alpha_r: 0.0005}
YAML
{
  echo "name: fleet"
  echo "defaults: {identify: [--plant, known.yaml, --free, \"k_l,k_r,alpha_l,alpha_r\", --no-plots]}"
  echo "jobs:"
  for i in $(seq 1 $N); do echo "  - {name: axis_$i, command: identify, args: [--log, logs/axis_$i.csv]}"; done
} > fleet.yaml
"$GTS" -q batch fleet.yaml --workers 1 --out serial
"$GTS" -q batch fleet.yaml --workers 2 --out workers2
runs=(workers2)
if [ "$MPI" = 1 ]; then
  ROOT=(); if [ "$(id -u)" = 0 ]; then ROOT=(--allow-run-as-root); fi
  mpirun -np 2 --oversubscribe "${ROOT[@]}" "$GTS" -q batch fleet.yaml --out mpi2
  runs+=(mpi2)
fi
/usr/bin/python3 - "$N" serial "${runs[@]}" <<'PY'
import csv, json, sys
n, serial, others = int(sys.argv[1]), sys.argv[2], sys.argv[3:]
def summary(d):
    rows = list(csv.DictReader(l for l in open(f"{d}/summary.csv") if not l.startswith("#")))
    assert len(rows) == n, (d, len(rows))
    for r in rows:
        assert r["exit_code"] == "0" and r["status"] == "ok", (d, r)
    return rows
summary(serial)
for i in range(1, n + 1):
    w, s = 1 + 0.15 * (i - 1), 1 / (1 + 0.02 * (i - 1))
    truth = {"alpha_l": 0.002 * w, "alpha_r": 0.001 * w, "k_l": 0.2 * s, "k_r": 0.3 * s}
    est = json.load(open(f"{serial}/axis_{i}/report.json"))["estimates"]
    for k, v in truth.items():
        err = abs(est[k]["value"] - float(f"{v:.6g}")) / v
        assert err < 0.01, f"axis_{i} {k}: {est[k]['value']} vs {v:.6g} ({100 * err:.2f} %)"
for d in others:
    rows = summary(d)
    if d.startswith("mpi"):
        assert {r["rank"] for r in rows} == {"0", "1"}, [r["rank"] for r in rows]
    for i in range(1, n + 1):
        a = open(f"{serial}/axis_{i}/identified.yaml", "rb").read()
        b = open(f"{d}/axis_{i}/identified.yaml", "rb").read()
        assert a == b, f"{d}/axis_{i}/identified.yaml differs from the serial run's"
print(f"fleet: {n} axes identified within 1 % of their wear; identical in: {', '.join(others)}")
PY
