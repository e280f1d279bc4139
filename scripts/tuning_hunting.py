#!/usr/bin/env python3
"""Hunting check of tuned designs: contact_decay_rate (closed form) against long runs.

For each run folder (report.json + design.yaml of gts tune): the design's contact_decay_rate
and rest_decay_rate on tune_paper's definition (evaluated by gts tune with the design as its
baseline and no search), then `gts simulate design.yaml` for 1000 s from six initial states;
the load's motion over the last 100 s tells a loop at rest (0) from one that hunts.

    python3 scripts/tuning_hunting.py build/gts results/tuning LABEL=DIR ... > hunting.md
"""
import csv
import json
import os
import subprocess
import sys
import tempfile

X0 = [("paper x0 (2, 0.5, 10, 1)", "{theta_l: 2.0, omega_l: 0.5, theta_m: 10.0, omega_m: 1.0}"),
      ("(1.9, 0, 9.5, 0)", "{theta_l: 1.9, omega_l: 0.0, theta_m: 9.5, omega_m: 0.0}"),
      ("rest at 0", "{theta_l: 0.0, omega_l: 0.0, theta_m: 0.0, omega_m: 0.0}"),
      ("(2.1, -0.5, 10.5, -1)", "{theta_l: 2.1, omega_l: -0.5, theta_m: 10.5, omega_m: -1.0}"),
      ("(1.99, 0, 9.95, 0)", "{theta_l: 1.99, omega_l: 0.0, theta_m: 9.95, omega_m: 0.0}"),
      ("(2, 0, 10.004, 0)", "{theta_l: 2.0, omega_l: 0.0, theta_m: 10.004, omega_m: 0.0}")]
T_FINAL, TAIL = 1000.0, 100.0


def poles_yaml(poles):
    out = []
    for z in poles:
        if z["im"] > 0:
            out.append("{re: %r, im: %r}" % (z["re"], z["im"]))
        elif z["im"] == 0:
            out.append(repr(z["re"]))
    return "[%s]" % ", ".join(out)


def decay_rates(gts, design, tmp):
    """contact_decay_rate and rest_decay_rate of a design on tune_paper's definitions."""
    out = os.path.join(tmp, "eval")
    subprocess.run([gts, "tune", "--no-plots", "--out", out,
                    "--set", "baseline.rho=%r" % design["rho"],
                    "--set", "baseline.poles=" + poles_yaml(design["poles"]),
                    "--set", "solver.global_max_evals=0", "--set", "solver.local_max_evals=1",
                    "--set", "solver.screen_points=0", "--set", "solver.local_starts=1"],
                   check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    m = json.load(open(os.path.join(out, "report.json")))["baseline"]["metrics"]
    return m["contact_decay_rate"], m["rest_decay_rate"], m["steady_state_error_worst"]


def load_motion(gts, design_yaml, x0, tmp):
    out = os.path.join(tmp, "sim")
    subprocess.run([gts, "simulate", design_yaml, "--no-plots", "--out", out,
                    "--set", "simulation.t_final=%g" % T_FINAL, "--set", "simulation.output_dt=0.1",
                    "--set", "initial_state=" + x0],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    rows = list(csv.DictReader(open(os.path.join(out, "trajectory.csv"))))
    tail = [float(r["theta_l"]) for r in rows if float(r["t"]) >= T_FINAL - TAIL]
    return max(tail) - min(tail), float(rows[-1]["ref"]) - float(rows[-1]["theta_l"])


def main():
    gts, root, runs = sys.argv[1], sys.argv[2], sys.argv[3:]
    print("# Hunting check (`python3 scripts/tuning_hunting.py`)\n")
    print("Load motion max − min of θ_l over the last %g s of a %g s `gts simulate design.yaml` run "
          "from each initial state (0: at rest; hunting: a limit cycle through the flanks). "
          "contact_decay_rate on tune_paper's definition (contact stiffness 1 %%…100 %% of "
          "max(k_l, k_r)); < 0: the loop at rest is unstable against some contact.\n" % (TAIL, T_FINAL))
    print("| design | worst-case ss error [rad] | rest decay [1/s] | contact decay [1/s] | "
          + " | ".join(label for label, _ in X0) + " | hunts from |")
    print("|---|---|---|---|" + "---|" * len(X0) + "---|")
    with tempfile.TemporaryDirectory() as tmp:
        for run in runs:
            label, d = run.split("=", 1)
            folder = os.path.join(root, d)
            design = json.load(open(os.path.join(folder, "report.json")))["design"]
            contact, rest, ss = decay_rates(gts, design, tmp)
            motions = [load_motion(gts, os.path.join(folder, "design.yaml"), x0, tmp)[0] for _, x0 in X0]
            hunts = sum(1 for m in motions if m > 1e-6)
            print("| %s (`%s`) | %.4g | %.4g | %.4g | %s | %d of %d |" % (
                label, d, ss, rest, contact, " | ".join("%.2g" % m for m in motions), hunts, len(X0)))
            sys.stdout.flush()


if __name__ == "__main__":
    main()
