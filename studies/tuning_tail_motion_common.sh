# Sourced by studies/tuning_nlopt_ipopt.sh and studies/tuning_second_order.sh after they set
# GTS and OUT: the scratch folder for CPU times, and `run`/`cpu` on the earlier formulation of
# tune_paper (sessions 2-3), which those studies are about: tail_motion <= 1e-5 rad instead of
# contact_decay_rate, one COBYLA start, four Ipopt starts. That tune_paper is today's
# tune_paper_margins.yaml (its pole box and solver options; band_margin 0 as then).
SIM=$(mktemp -d)   # scratch: CPU times
trap 'rm -rf "$SIM"' EXIT
mkdir -p "$OUT"
TAIL=(--set constraints.contact_decay_rate=~ --set "constraints.tail_motion={max: 1.0e-5}"
      --set solver.local_starts=1 --set solver.multistart=4)
# run SUBCOMMAND ARGS...: gts SUBCOMMAND on that formulation, user CPU time kept for cpu().
run() { echo "== gts $*" >&2; /usr/bin/time -f "%U" -o "$SIM/cpu" "$GTS" "$1" embedded:tune_paper_margins "${TAIL[@]}" "${@:2}" || echo "(exit $?)" >&2; }
cpu() { tail -n 1 "$SIM/cpu" > "$OUT/$1/cpu_seconds.txt"; }  # user CPU [s] of the last run
# The design variables of a report, as a YAML list for design.initial.
vars() { /usr/bin/python3 studies/design_variables.py "$1"; }
