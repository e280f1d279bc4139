#!/usr/bin/env python3
"""Compares two result trees (e.g. results/ written by `make` before and after a refactor):
every file present in either, byte for byte, except the fields that measure the run itself.

    python3 scripts/compare_results.py DIR_A DIR_B [--show N]

JSON files are compared as data with the keys wall_time, run_id, elapsed, seconds and
*_wall_time (at any depth) removed; CSV files without their wall_time column; Markdown with
durations "(12.3 s)" masked; .gts-run manifests (run ids) are skipped; every other file byte
for byte, text files showing their first differing lines. Exit 0 when equal, 1 otherwise.
"""
import csv
import io
import json
import os
import re
import sys

IGNORED_KEYS = {"wall_time", "run_id", "elapsed", "seconds"}
DURATION = re.compile(r"\(\d+(?:\.\d+)? s\)")


def csv_without_wall_time(data):
    text = data.decode(errors="replace")
    lines = [l for l in text.splitlines() if not l.startswith("#")]
    rows = list(csv.reader(io.StringIO("\n".join(lines))))
    if not rows or "wall_time" not in rows[0]:
        return data
    i = rows[0].index("wall_time")
    return [r[:i] + r[i + 1:] for r in rows]


def strip(v):
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items()
                if k not in IGNORED_KEYS and not k.endswith("_wall_time")}
    if isinstance(v, list):
        return [strip(x) for x in v]
    return v


def files(root):
    out = set()
    for d, _, names in os.walk(root):
        for n in names:
            if n == ".gts-run" or ".tmp." in n:
                continue
            out.add(os.path.relpath(os.path.join(d, n), root))
    return out


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    show = 3
    if "--show" in sys.argv:
        show = int(sys.argv[sys.argv.index("--show") + 1])
        args.remove(str(show))
    a, b = args
    fa, fb = files(a), files(b)
    bad = 0
    for f in sorted(fa ^ fb):
        print(f"only in {a if f in fa else b}: {f}")
        bad += 1
    same = 0
    for f in sorted(fa & fb):
        pa, pb = os.path.join(a, f), os.path.join(b, f)
        da, db = open(pa, "rb").read(), open(pb, "rb").read()
        if f.endswith(".json"):
            try:
                equal = strip(json.loads(da)) == strip(json.loads(db))
            except ValueError:
                equal = da == db
        elif f.endswith(".csv"):
            equal = da == db or csv_without_wall_time(da) == csv_without_wall_time(db)
        elif f.endswith(".md"):
            equal = DURATION.sub("(T s)", da.decode(errors="replace")) == DURATION.sub(
                "(T s)", db.decode(errors="replace"))
        else:
            equal = da == db
        if equal:
            same += 1
            continue
        bad += 1
        print(f"differs: {f}")
        if f.endswith((".md", ".csv", ".yaml", ".txt", ".gp", ".json")):
            la, lb = da.decode(errors="replace").splitlines(), db.decode(errors="replace").splitlines()
            shown = 0
            for i in range(max(len(la), len(lb))):
                x = la[i] if i < len(la) else "<none>"
                y = lb[i] if i < len(lb) else "<none>"
                if x != y and shown < show:
                    print(f"  line {i + 1}:\n    - {x[:200]}\n    + {y[:200]}")
                    shown += 1
    print(f"compare_results: {same} files equal, {bad} differ or are missing")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
