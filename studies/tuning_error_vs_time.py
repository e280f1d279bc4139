#!/usr/bin/python3
"""|r - y(t)| over 10-1000 s for named designs, from every start of tune_paper, and the
headline numbers of each design (results/tuning/README.md, "Headlines").

  studies/tuning_error_vs_time.py GTS OUT_DIR STARTS_REPORT LABEL=REPORT [LABEL=REPORT ...]

STARTS_REPORT: a gts tune report.json whose scenarios are the starts (tune_paper's eight).
Each LABEL=REPORT: a gts tune report.json whose tuned design is simulated; LABEL=paper simulates
that report's baseline design. Every run: gts simulate, the hard plant, 1000 s, 50 ms grid.
Writes OUT_DIR/error_vs_time.csv, error_vs_time.gp, error_vs_time.png and headlines.md.
"""
import json
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

gts, out, starts_report = sys.argv[1], sys.argv[2], sys.argv[3]
designs = [a.split("=", 1) for a in sys.argv[4:]]
os.makedirs(out, exist_ok=True)
work = tempfile.mkdtemp(prefix="gts_error_vs_time_")  # the 1000 s runs: scratch, not results
sr = json.load(open(starts_report))
starts = [(s["name"], s["initial_state"]) for s in sr["tuned"]["scenarios"]]
plant = sr["tuned"]["scenarios"][0]["plant"]
T = 1000.0


def design_of(label, path):
    r = json.load(open(path))
    d = r["baseline"]["design"] if label == "paper" else r["design"]
    poles = []
    for z in d["poles"]:
        if z["im"] > 0:
            poles.append("{re: %r, im: %r}" % (z["re"], z["im"]))
        elif z["im"] == 0:
            poles.append(repr(z["re"]))
    return d["rho"], "[" + ", ".join(poles) + "]", r


def run(label, rho, poles, name, x0):
    stem = re.sub(r"[^A-Za-z0-9_.-]", "_", f"{label}_{name}")
    d = os.path.join(work, stem)
    y = os.path.join(work, stem + ".yaml")
    with open(y, "w") as f:
        f.write("name: %s\n" % stem)
        f.write("plant: {%s}\n" % ", ".join("%s: %r" % kv for kv in plant.items()))
        f.write("initial_state: {theta_l: %r, omega_l: %r, theta_m: %r, omega_m: %r}\n" % tuple(x0))
        f.write("reference: {type: step, value: 2.0}\n")
        f.write("controller: {type: fl, rho: %r, poles: %s}\n" % (rho, poles))
        f.write("simulation: {t_final: %r, rtol: 1.0e-8, atol: 1.0e-10, output_dt: 0.05}\n" % T)
        f.write("metrics: {windows: [[4, 100], [4, 1000]], error_times: [10, 100, 1000], rest_tol: 1.0e-6}\n")
    subprocess.run([gts, "simulate", y, "--no-plots", "--out", d], check=True, capture_output=True)
    # '#' lines (the units line above the header) skipped: genfromtxt would take a commented
    # first line for the names.
    with open(os.path.join(d, "trajectory.csv")) as f:
        a = np.genfromtxt([l for l in f if not l.startswith("#")], delimiter=",", names=True)
    return a["t"], np.abs(a["ref"] - a["theta_l"]), json.load(open(os.path.join(d, "metrics.json")))


cols = {}
rows = []
per_start = {}  # label -> start -> metrics
for label, path in designs:
    rho, poles, rep = design_of(label, path)
    worst, m_all = None, {}
    for name, x0 in starts:
        t, e, m = run(label, rho, poles, name, x0)
        cols.setdefault("t", t)
        label_col = re.sub(r"[^A-Za-z0-9_]", "_", label)
        worst = e if worst is None else np.maximum(worst, e)
        if name == "paper":
            cols[f"{label_col}_paper_x0"] = e
        m_all[name] = m
    cols[f"{label_col}_worst"] = worst
    per_start[label] = m_all
    def wmax(key, i):
        return max(m[key][i]["value"] for m in m_all.values())
    ttr = [m["time_to_rest"] for m in m_all.values()]
    rows.append({
        "label": label, "rho": rho, "poles": poles,
        "e10_paper": m_all["paper"]["error_at"][0]["value"], "e100_paper": m_all["paper"]["error_at"][1]["value"],
        "e10": wmax("error_at", 0), "e100": wmax("error_at", 1), "e1000": wmax("error_at", 2),
        "win": wmax("window_error", 0),
        "rest": None if any(x is None for x in ttr) else max(ttr),
        "eq": m_all["paper"]["steady_state_error_worst"],
        "rate": m_all["paper"].get("rest_decay_rate"),
    })

names = list(cols)
# For the plot (log time axis): the largest error of each design in each of 1500 log-spaced
# bins of [10, 1000] s, so the file stays small and no peak is lost.
t_all = cols["t"]
edges = np.geomspace(10.0, T, 1501)
idx = np.digitize(t_all, edges) - 1
keep = (idx >= 0) & (idx < 1500)
binned = {"t": []}
for n in names[1:]:
    binned[n] = []
for b in np.unique(idx[keep]):
    sel = idx == b
    binned["t"].append(t_all[sel].mean())
    for n in names[1:]:
        binned[n].append(cols[n][sel].max())
np.savetxt(os.path.join(out, "error_vs_time.csv"), np.column_stack([binned[n] for n in names]), delimiter=",",
           header="# units: " + ",".join(["s"] + ["rad"] * (len(names) - 1)) + "\n" + ",".join(names),
           comments="", fmt="%.9g")
colors = ["#ff7f0e", "#1f77b4", "#2ca02c", "#d62728", "#9467bd"]
plots = []
for i, (label, _) in enumerate(designs):
    c = colors[i % len(colors)]
    lc_ = re.sub(r"[^A-Za-z0-9_]", "_", label)
    plots.append(f"'error_vs_time.csv' using 1:'{lc_}_worst' with lines lw 2.2 lc rgb '{c}' title '{label}: worst over the 8 starts'")
    plots.append(f"'error_vs_time.csv' using 1:'{lc_}_paper_x0' with lines lw 1.2 dt 2 lc rgb '{c}' title '{label}: from the paper x0'")
with open(os.path.join(out, "error_vs_time.gp"), "w") as f:
    f.write("""set terminal pngcairo size 1000,700 enhanced font ',11'
set output 'error_vs_time.png'
set datafile separator ','
set logscale xy
set xrange [10:1000]
set format y '10^{%L}'
set grid
set key bottom left opaque box font ',10'
set xlabel 't [s]'
set ylabel '|r - y(t)| [rad]'
set title 'Load error over 10-1000 s on the hard plant, from the 8 starts of tune\\_paper'
plot """ + ", \\\n     ".join(plots) + "\n")
subprocess.run(["gnuplot", "error_vs_time.gp"], cwd=out, check=True)


def f(x, fmt="%.3g"):
    return "–" if x is None else fmt % x


with open(os.path.join(out, "headlines.md"), "w") as h:
    h.write("# Headlines: every named design from the 8 starts of tune_paper (1000 s runs)\n\n")
    h.write("Generated by `studies/tuning_error_vs_time.py` (gts simulate, hard plant, exact finite-time metrics).\n")
    h.write("Worst case over the starts unless marked \"x0\" (the paper's initial state). Time to rest: the last\n")
    h.write("time |y - y(1000 s)| > 1 µrad, worst over the starts. Equilibrium error: `steady_state_error_worst`.\n\n")
    h.write("| design | ϱ | poles | error at 10 s (x0) | error at 100 s (x0) | error at 10 s | error at 100 s | error at 1000 s | max error over [4, 100] s | time to rest [s] | 1/rest_decay_rate [s] | equilibrium error |\n")
    h.write("|---|---|---|---|---|---|---|---|---|---|---|---|\n")
    for r in rows:
        tau = None if not r["rate"] else 1.0 / r["rate"]
        h.write(f"| {r['label']} | {r['rho']:.4g} | {r['poles']} | {f(r['e10_paper'])} | {f(r['e100_paper'])} | "
                f"{f(r['e10'])} | {f(r['e100'])} | {f(r['e1000'])} | {f(r['win'])} | {f(r['rest'], '%.1f')} | "
                f"{f(tau, '%.3g')} | {f(r['eq'])} |\n")
    labels = [l for l, _ in designs[:2]]
    if len(labels) == 2:
        a, b = labels
        h.write(f"\n## From every start: {b} against {a}\n\n")
        h.write(f"| start | max error over [4, 100] s: {a} | {b} | ratio | error at 10 s: {a} | {b} | error at 100 s: {a} | {b} |\n")
        h.write("|---|---|---|---|---|---|---|---|\n")
        for name, _ in starts:
            ma, mb = per_start[a][name], per_start[b][name]
            wa, wb = ma["window_error"][0]["value"], mb["window_error"][0]["value"]
            ratio = "–" if wa == 0 else "%.3f" % (wb / wa)
            h.write(f"| {name} | {wa:.3g} | {wb:.3g} | {ratio} | {ma['error_at'][0]['value']:.3g} | "
                    f"{mb['error_at'][0]['value']:.3g} | {ma['error_at'][1]['value']:.3g} | {mb['error_at'][1]['value']:.3g} |\n")
print(open(os.path.join(out, "headlines.md")).read())
subprocess.run(["rm", "-rf", work])
