#!/usr/bin/env python3
"""Identify the backlash from a log held in a pandas DataFrame, tune a controller for the
identified plant, and plot the tuned response against the paper's design (matplotlib).

    PYTHONPATH=build/python python3 examples/python/identify_tune_plot.py [OUT.png]

The "log" is simulated here (the paper's plant under PD tracking a sine, exact sensors); with
your drive's log, build the DataFrame from it instead (columns t [s], tau [N·m], theta_m,
theta_l [rad]; README "Identifying your drive's backlash")."""
import os
import sys
import tempfile

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

import gts  # noqa: E402

out = sys.argv[1] if len(sys.argv) > 1 else "identify_tune_plot.png"

# 1. A log as a DataFrame.
run = gts.simulate("embedded:identify_paper_pd_sine")
log = pd.DataFrame({"t": run.t, "tau": run.tau, "theta_m": run.theta_m, "theta_l": run.theta_l})

# 2. Identify the gap: the plant's other parameters known, guesses off by a factor of 2.
plant = {"J_m": 0.01, "J_l": 0.5, "c_m": 0.1, "c_l": 0.12, "N0": 5, "k_l": 0.4, "k_r": 0.15,
         "alpha_l": 0.001, "alpha_r": 0.002}
fit = gts.identify(log, plant=plant, free=["k_l", "k_r", "alpha_l", "alpha_r"])
print("identify:", fit.status)
for name, e in fit.estimates.items():
    print(f"  {name} = {e['value']:.6g} ± {e['std']:.2g}")
identified = dict(plant, **{n: e["value"] for n, e in fit.estimates.items()})

# 3. Tune for the identified plant (small budgets: a quick example).
t = gts.tune("embedded:tune_paper", plant=identified,
             sets=["solver.global_max_evals=200", "solver.local_max_evals=200"])
print("tune:", t.status, "objective", t.report["objective"],
      "(paper's design:", t.report["baseline"]["objective"], ")")

# 4. The tuned design against the paper's, on the identified plant.
with tempfile.TemporaryDirectory() as tmp:
    design = os.path.join(tmp, "design.yaml")  # a gts simulate problem: the tuned controller
    with open(design, "w", encoding="utf-8") as f:
        f.write(t.design_yaml)
    tuned = gts.simulate(design, plant=identified)
paper = gts.simulate("embedded:paper_fl_step_rho20", plant=identified,
                     simulation__t_final=tuned.t[-1])
fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
for r, label in ((paper, "paper's design (ϱ = 20, poles −3)"), (tuned, "tuned")):
    ax[0].semilogy(r.t, abs(r.ref - r.theta_l) + 1e-12, label=label)
    ax[1].plot(r.t, r.tau, label=label)
ax[0].set_ylabel("|r − y| [rad]")
ax[1].set_ylabel("τ [N·m]")
ax[1].set_xlabel("t [s]")
ax[0].legend()
fig.tight_layout()
fig.savefig(out, dpi=100)
print("wrote", out)
