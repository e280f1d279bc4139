#!/usr/bin/env python3
"""The design variables of a gts tune report as a YAML list, for --set design.initial=...
(studies/tuning_tail_motion_common.sh).
    python3 studies/design_variables.py report.json"""
import json
import sys

print("[%s]" % ", ".join(repr(v["value"]) for v in json.load(open(sys.argv[1]))["design"]["variables"]))
