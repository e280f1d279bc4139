#!/usr/bin/env python3
"""Hunting check of tuned designs: `gts verify --design` claim 8.6 for each run folder.

For each run folder (design.yaml of gts tune): the design's worst-case steady-state error on
its nominal plant (`gts simulate design.yaml`), then `gts verify --design design.yaml`, whose claim 8.6
gives the closed-form rest_decay_rate and contact_decay_rate and 1000 s runs on the hard
plant from 11 initial states (analysis/hunting_check.hpp; hunting_runs.csv): the load's
motion over the last 100 s tells a loop at rest (0) from one that hunts (a limit cycle) or
still creeps.

    python3 studies/tuning_hunting.py build/gts results/tuning LABEL=DIR ... > hunting.md
"""
import csv
import json
import os
import subprocess
import sys
import tempfile

# The first six starts of hunting_starts (r = 2, Table I), for the table's columns.
STARTS = ["x0 (2, 0.5, 10, 1)", "rest at 0", "(1.9, 0, 9.5, 0)", "(2.1, −0.5, 10.5, −1)",
          "(1.99, 0, 9.95, 0)", "(2, 0, 10.004, 0)", "(2, 0, 9.995, 0)"]


def verify(gts, design_yaml, tmp):
    out = os.path.join(tmp, "verify")
    subprocess.run([gts, "verify", "--design", design_yaml, "--scenarios", "1", "--no-plots",
                    "--out", out], check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    claims = json.load(open(os.path.join(out, "verification.json")))["claims"]
    row = next(c for c in claims if c["id"] == "8.6")
    runs = [r for r in csv.reader(l for l in open(os.path.join(out, "hunting_runs.csv"))
                                  if not l.startswith("#"))]
    header, runs = runs[0], runs[1:]
    runs = [dict(zip(header, r)) for r in runs]
    return row, runs


def ss_error(gts, design_yaml, tmp):
    """Worst-case steady-state error of the design on its own (nominal) plant: gts simulate."""
    out = os.path.join(tmp, "sim")
    subprocess.run([gts, "simulate", design_yaml, "--no-plots", "--out", out], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return json.load(open(os.path.join(out, "metrics.json")))["steady_state_error_worst"]


def cell(run):
    m = float(run["tail_load_motion"])
    if run["at_rest"] == "1":
        return "0"
    return "%.2g%s" % (m, " (cycle)" if run["limit_cycle"] == "1" else "")


def main():
    gts, root, runs = sys.argv[1], sys.argv[2], sys.argv[3:]
    print("# Hunting check (`python3 studies/tuning_hunting.py`)\n")
    print("`gts verify --design design.yaml`, claim 8.6, for each design: the closed-form rest and "
          "contact decay rates (contact stiffness 1 %…100 % of max(k_l, k_r); < 0: the loop at rest "
          "is unstable against some contact) and 1000 s runs on the hard plant from 11 starts "
          "(analysis/hunting_check.hpp). Each cell: the load's motion max − min of θ_l over the "
          "last 100 s [rad] (0: at rest; \"cycle\": a limit cycle, the loop hunts; otherwise it "
          "still creeps). The first seven starts are named; the last four are seeded random "
          "states around r.\n")
    print("| design | worst-case ss error [rad] | rest decay [1/s] | contact decay [1/s] | "
          + " | ".join(STARTS) + " | 4 random | not at rest (of 11) | limit cycles | claim 8.6 |")
    print("|---|---|---|---|" + "---|" * (len(STARTS) + 4))
    with tempfile.TemporaryDirectory() as tmp:
        for run in runs:
            label, d = run.split("=", 1)
            folder = os.path.join(root, d)
            ss = ss_error(gts, os.path.join(folder, "design.yaml"), tmp)
            row, hr = verify(gts, os.path.join(folder, "design.yaml"), tmp)
            n = row["numbers"]
            rand = [r for r in hr[len(STARTS):]]
            rand_cell = "0" if all(r["at_rest"] == "1" for r in rand) else \
                "%d moving" % sum(1 for r in rand if r["at_rest"] != "1")
            print("| %s (`%s`) | %.4g | %.4g | %.4g | %s | %s | %d | %d | %s |" % (
                label, d, ss, n["rest_decay_rate"], n["contact_decay_rate"],
                " | ".join(cell(r) for r in hr[:len(STARTS)]), rand_cell,
                int(n["runs_not_at_rest"]), int(n["runs_limit_cycle"]), row["verdict"]))
            sys.stdout.flush()


if __name__ == "__main__":
    main()
