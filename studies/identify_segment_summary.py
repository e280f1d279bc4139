#!/usr/bin/env python3
"""summary.md of the segment-length study (studies/identify_segment_study.sh): per segment
length and parameter, the spread of the estimates over the seeds against the robust and the
model standard errors, and their 95 % coverage.
    python3 studies/identify_segment_summary.py results/identification/segment_study"""
import json, sys, os
out = sys.argv[1]
rows = ["| segment | samples | parameter | spread | robust std | spread/robust | coverage robust | model std | spread/model | coverage model |",
        "|---|---|---|---|---|---|---|---|---|---|"]
for len_ in ["0.01", "0.022", "auto", "0.1", "0.2"]:
    mc = json.load(open(os.path.join(out, len_, "monte_carlo.json")))
    rep = json.load(open(os.path.join(out, len_, "report.json")))
    S = rep["fit_percent"][0]["samples_per_segment"]
    for name, p in mc["parameters"].items():
        rows.append(f"| {len_} s | {S} | {name} | {p['spread']:.3g} | {p['mean_std']:.3g} | {p['spread_over_std']:.2f} | "
                    f"{100*p['coverage95']:.0f} % | {p['mean_std_model']:.3g} | {p['spread_over_std_model']:.2f} | {100*p['coverage95_model']:.0f} % |")
open(os.path.join(out, "summary.md"), "w").write("\n".join(rows) + "\n")
print("\n".join(rows))
