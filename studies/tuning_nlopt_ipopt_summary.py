#!/usr/bin/env python3
"""Table of results/tuning/equilibrium/tail_motion/nlopt_ipopt/ (studies/tuning_nlopt_ipopt.sh): each run's design,
and whether `gts simulate` of its design.yaml reproduces the metrics of its report.json.
    python3 studies/tuning_nlopt_ipopt_summary.py build/gts results/tuning/equilibrium/tail_motion/nlopt_ipopt ["name=folder" ...]"""
import json
import os
import subprocess
import sys
import tempfile

gts, out = sys.argv[1], sys.argv[2]
# Other folders: further arguments "name=folder" replace the rows below
# (studies/tuning_second_order.sh).
custom = [tuple(a.split("=", 1)) for a in sys.argv[3:]]
rows = custom or [("NLopt pipeline (`gts tune`, results/tuning/equilibrium/tail_motion/nlopt/)", "results/tuning/equilibrium/tail_motion/nlopt"),
        ("Ipopt pipeline (`gts tune --solver ipopt`): hybrid start + screening, trust region", out + "/ipopt_tr"),
        ("Ipopt (trust region) started at NLopt's design", out + "/ipopt_tr_from_nlopt"),
        ("NLopt local stage (COBYLA) from row 2's design", out + "/nlopt_from_ipopt_tr"),
        ("NLopt local stage (COBYLA) from row 3's design", out + "/nlopt_from_ipopt_tr_from_nlopt")]
keys = ["steady_state_error_worst", "final_error", "torque_peak", "settling_time", "iae",
        "contact_switches", "peak_deviation"]


def agree(a, b, k):
    # 1e-9 relative; the final error r - y(t_f) is a difference near r = 2 rad, which the
    # design.yaml round trip of the poles perturbs at the ulp level of r: 1e-12 rad absolute.
    return abs(a - b) <= 1e-9 * max(abs(a), abs(b)) or (k == "final_error" and abs(a - b) <= 1e-12)


print("| run | status | worst-case ss error [rad] | torque peak [N·m] | settling [s] | rest decay [1/s] | tail motion [rad] | ϱ | 1000 s rest check: final error [rad], limit cycle | user CPU [s] | `gts simulate design.yaml` |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
with tempfile.TemporaryDirectory() as tmp:
    for i, (name, d) in enumerate(rows):
        r = json.load(open(d + "/report.json"))
        m = r["metrics"]
        cpu_file = d + "/cpu_seconds.txt"
        cpu = open(cpu_file).read().strip() if os.path.exists(cpu_file) else "4.3 (bench_tune)"
        sim = os.path.join(tmp, str(i))
        subprocess.run([gts, "simulate", d + "/design.yaml", "--no-plots", "--out", sim],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        s = json.load(open(sim + "/metrics.json"))
        t = r["tuned"]["scenarios"][0]["metrics"]
        bad = [k for k in keys if not agree(s[k], t[k], k)]
        check = "7 metrics agree" if not bad else "DIFFER: " + ", ".join(bad)
        rc = r["rest_check"]
        rest = "%.2e, %s" % (rc["final_error"], "**yes**" if rc["limit_cycle"] else "no")
        print("| %s | %s | %.4e | %.4f | %.3f | %.4f | %.3e | %.4g | %s | %s | %s |" % (
            name, r["status"], r["objective"], m["torque_peak"], m["settling_time"],
            m["rest_decay_rate"], m["tail_motion"], r["design"]["rho"], rest, cpu, check))
print()
for name, d in rows:
    print("- %s: %s" % (name, json.load(open(d + "/report.json"))["solver"]["description"]))
