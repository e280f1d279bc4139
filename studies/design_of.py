#!/usr/bin/env python3
"""The design of a gts tune report as "rho|[poles]", for --set baseline.rho / baseline.poles
(studies/tuning_equilibrium.sh): each complex pair once, by its upper member.
    python3 studies/design_of.py report.json"""
import json
import sys

d = json.load(open(sys.argv[1]))["design"]
ps = []
for z in d["poles"]:
    if z["im"] > 0:
        ps.append("{re: %r, im: %r}" % (z["re"], z["im"]))
    elif z["im"] == 0:
        ps.append(repr(z["re"]))
print("%r|[%s]" % (d["rho"], ", ".join(ps)))
