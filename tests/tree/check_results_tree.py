#!/usr/bin/env python3
"""What of results/ is committed (issue 12, results/.gitignore): the committed tree stays under
5 MB, no committed file is one the ignore rules say is regenerated, no committed CSV is larger
than a summary (64 kB) and no JSON larger than 100 kB, and every relative link of a committed
Markdown file under results/ (and of the top-level README) reaches a committed file or folder.

    python3 tests/tree/check_results_tree.py [repo]      exit 0 clean, 1 with the failures listed,
                                                          77 outside a git checkout
"""
import os
import re
import subprocess
import sys

LIMIT_TOTAL = 5_000_000
LIMIT = {".csv": 64_000, ".json": 100_000}
LINK = re.compile(r"\]\(([^)\s]+)\)")


def git(repo, *args):
    return subprocess.check_output(["git", "-C", repo, *args], text=True).split("\0")


def main():
    repo = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
    if subprocess.run(["git", "-C", repo, "rev-parse", "--git-dir"], capture_output=True).returncode:
        print(f"{repo} is not a git checkout: nothing to check")
        return 77  # ctest: skipped (SKIP_RETURN_CODE)
    every = [f for f in git(repo, "ls-files", "-z") if f]
    files = [f for f in every if f.startswith("results/") or f == "README.md"]
    tracked = set(every)
    folders = {os.path.dirname(f) for f in every}
    folders |= {p for d in list(folders) for p in [d[: i] for i in range(len(d)) if d[i] == "/"]}
    failures = []
    total = sum(os.path.getsize(os.path.join(repo, f)) for f in files if f.startswith("results/"))
    if total > LIMIT_TOTAL:
        failures.append(f"results/ in git is {total / 1e6:.2f} MB (limit {LIMIT_TOTAL / 1e6:g} MB)")
    ignored = [f for f in git(repo, "ls-files", "-z", "-ci", "--exclude-standard", "--", "results") if f]
    failures += [f"{f}: committed, but results/.gitignore says it is regenerated" for f in ignored]
    for f in files:
        limit = LIMIT.get(os.path.splitext(f)[1])
        size = os.path.getsize(os.path.join(repo, f))
        if limit and size > limit:
            failures.append(f"{f}: {size} bytes (a committed {os.path.splitext(f)[1]} is at most {limit})")
    for f in files:
        if not f.endswith(".md"):
            continue
        text = open(os.path.join(repo, f), encoding="utf-8").read()
        text = re.sub(r"```.*?```", "", text, flags=re.S)  # code blocks are not links
        for line_no, line in enumerate(text.splitlines(), 1):
            for target in LINK.findall(line):
                if re.match(r"[a-z]+:", target) or target.startswith("#"):
                    continue
                path = os.path.normpath(os.path.join(os.path.dirname(f), target.split("#")[0]))
                if path not in tracked and path not in folders and path != ".":
                    failures.append(f"{f}:{line_no}: link to {target}, which is not committed")
    for msg in failures:
        print(msg)
    print(f"results/ in git: {len([f for f in files if f.startswith('results/')])} files, "
          f"{total / 1e6:.2f} MB; {len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
