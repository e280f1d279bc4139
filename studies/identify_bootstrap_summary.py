#!/usr/bin/env python3
"""Summary table of a `gts identify` Monte Carlo run with `covariance: bootstrap`
(results/identification/bootstrap/README.md): per parameter the spread of the estimates over
the seeds against the mean bootstrap, sandwich and model standard errors, and the 95 %
coverage of the bootstrap interval (value ± 1.96 std), of the basic bootstrap interval, of the
sandwich and of the model covariance; then the runs' status and the bootstrap's share of the
fit's time (from report.json, the first seed's fit).

    python3 studies/identify_bootstrap_summary.py OUT_DIR     writes OUT_DIR/summary.md"""
import json
import os
import sys

out = sys.argv[1]
mc = json.load(open(os.path.join(out, "monte_carlo.json")))
rep = json.load(open(os.path.join(out, "report.json")))


def pct(x):
    return "–" if x is None else f"{100 * x:.0f} %"


rows = ["| parameter | spread | mean std: bootstrap | robust | model | spread / std: bootstrap | robust | model "
        "| 95 % coverage: bootstrap | basic | robust | model |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|"]
for name, p in mc["parameters"].items():
    sr = p.get("mean_std_robust")
    sr_txt = "–" if sr is None else f"{sr:.3g}"
    ratio_r = "–" if sr is None else f"{p['spread'] / sr:.2f}"
    rows.append(
        f"| {name} | {p['spread']:.3g} | {p['mean_std']:.3g} | {sr_txt} | "
        f"{p['mean_std_model']:.3g} | {p['spread_over_std']:.2f} | "
        f"{ratio_r} | {p['spread_over_std_model']:.2f} | "
        f"**{pct(p['coverage95'])}** | {pct(p.get('coverage95_bootstrap_basic'))} | "
        f"{pct(p.get('coverage95_robust'))} | {pct(p['coverage95_model'])} |")
b = rep.get("bootstrap", {})


def first(key):
    v = b.get(key) or [float("nan")]
    return f"{v[0]:.3g}"


rows.append("")
rows.append(f"{mc['runs_ok']}/{mc['runs']} runs ok; bootstrap of seed 1: {b.get('samples')} samples, "
            f"{b.get('failures')} failures, {b.get('wall_time', float('nan')):.2f} s of the fit's "
            f"{rep['wall_time']:.2f} s; counts found in the log: motor {first('quantum_theta_m')}, "
            f"load {first('quantum_theta_l')} rad; dither {first('dither_theta_m')}, "
            f"{first('dither_theta_l')} rad")
open(os.path.join(out, "summary.md"), "w").write("\n".join(rows) + "\n")
print("\n".join(rows))
