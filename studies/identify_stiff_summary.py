#!/usr/bin/env python3
"""Summary of results/identification/stiff/monte_carlo/seed_*.json (see
identify_stiff_monte_carlo.sh): per parameter the bias, the spread of the estimates over the
seeds, the mean robust and model standard errors, their ratio, the 95 % coverage and the
largest relative error; the status and wall time of each run."""
import glob, json, math, os, sys

out = sys.argv[1]
truth = {"k_l": 300.0, "k_r": 400.0, "alpha_l": 0.005, "alpha_r": 0.003}
runs = []
for f in sorted(glob.glob(os.path.join(out, "seed_*.json")), key=lambda p: int(p.split("_")[-1][:-5])):
    runs.append((int(f.split("_")[-1][:-5]), json.load(open(f))))
ok = [r for s, r in runs if r["status"] == "ok"]
summary = {"status": "ok" if ok else "failed", "runs": len(runs), "runs_ok": len(ok),
           "statuses": {str(s): r["status"] for s, r in runs},
           "wall_time": {str(s): r["wall_time"] for s, r in runs}, "parameters": {}}
rows = ["| parameter | truth | mean | bias | spread (std over seeds) | mean std (robust) | spread / std | 95 % coverage | mean std (model) | spread / std | coverage | largest error |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|"]
for name, t in truth.items():
    v = [r["estimates"][name]["value"] for r in ok]
    sd = [r["estimates"][name].get("std_robust", r["estimates"][name]["std"]) for r in ok]
    sm = [r["estimates"][name]["std_model"] for r in ok]
    n = len(v)
    if n < 2:
        continue
    mean = sum(v) / n
    spread = math.sqrt(sum((x - mean) ** 2 for x in v) / (n - 1))
    cov = sum(1 for x, s in zip(v, sd) if abs(x - t) <= 1.96 * s) / n
    covm = sum(1 for x, s in zip(v, sm) if abs(x - t) <= 1.96 * s) / n
    msd, msm = sum(sd) / n, sum(sm) / n
    worst = max(abs(x - t) / t for x in v)
    summary["parameters"][name] = {"truth": t, "mean": mean, "bias_relative": (mean - t) / t,
                                   "spread": spread, "mean_std": msd, "spread_over_std": spread / msd,
                                   "coverage95": cov, "mean_std_model": msm,
                                   "spread_over_std_model": spread / msm, "coverage95_model": covm,
                                   "largest_relative_error": worst}
    rows.append(f"| {name} | {t:g} | {mean:.7g} | {100*(mean-t)/t:+.4f} % | {spread:.3g} | {msd:.3g} | {spread/msd:.2f} | "
                f"{100*cov:.0f} % | {msm:.3g} | {spread/msm:.2f} | {100*covm:.0f} % | {100*worst:.3f} % |")
for s, r in runs:
    if r["status"] != "ok":
        errs = ", ".join(f"{n} {100*(r['estimates'][n]['value']-t)/t:+.3f} %" for n, t in truth.items())
        rows.append("")
        rows.append(f"seed {s}: status {r['status']} ({r['message'][:90]}…); errors {errs}")
        summary.setdefault("not_ok", {})[str(s)] = {"status": r["status"], "message": r["message"],
            "relative_errors": {n: (r["estimates"][n]["value"] - t) / t for n, t in truth.items()}}
# Coverage over every run, the not-converged ones included (their estimates and std count).
allr = [r for s, r in runs]
cov_all = {n: sum(1 for r in allr if abs(r["estimates"][n]["value"] - t) <= 1.96 * r["estimates"][n].get("std_robust", r["estimates"][n]["std"])) / len(allr)
           for n, t in truth.items()} if allr else {}
acc_all = sum(1 for r in allr if all(abs(r["estimates"][n]["value"] - t) / t < (0.005 if n.startswith("k") else 0.02)
                                    for n, t in truth.items()))
summary["coverage95_all_runs"] = cov_all
summary["accuracy_acceptance_all_runs"] = acc_all
rows.append("")
rows.append("over all runs (not converged included): robust 95 % coverage " +
            ", ".join(f"{n} {100*c:.0f} %" for n, c in cov_all.items()) +
            f"; k within 0.5 % and alpha within 2 %: {acc_all}/{len(allr)} runs")
wt = sorted(r["wall_time"] for s, r in runs)
rows.append("")
rows.append(f"{len(ok)}/{len(runs)} runs with status ok; wall time per fit: median {wt[len(wt)//2]:.1f} s, "
            f"range {wt[0]:.1f}–{wt[-1]:.1f} s" if wt else "no runs")
json.dump(summary, open(os.path.join(out, "summary.json"), "w"), indent=1)
open(os.path.join(out, "summary.md"), "w").write("\n".join(rows) + "\n")
print("\n".join(rows))
