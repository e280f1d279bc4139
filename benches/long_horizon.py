#!/usr/bin/python3
"""gts vs SciPy LSODA on the long horizon (issue 15, goal 2): the paper's FL step over 1000 s.

At rest the closed loop is stiff (eigenvalues down to -10 s^-1 against a slowest -0.24 s^-1):
explicit DOPRI5 is held at its stability bound, about 3.3 steps per simulated second, while
SciPy's LSODA switches to BDF. gts' default method `auto` switches to RODAS4 there
(src/sim/dopri5.hpp, "Stiffness switching").

Given the build directory it
  1. reads the final states (`bench_simulate --print-final --t-final=T --method=M`) of gts
     auto and gts explicit DOPRI5 at rtol 1e-8, and a tight reference (gts DOPRI5 at rtol
     1e-13, atol 1e-15), cross-checked by SciPy LSODA at rtol 1e-12;
  2. runs SciPy's solve_ivp (benches/peer_scipy.py, plain-Python right-hand side,
     mode-locked with terminal events like gts) with LSODA at rtol 1e-8, 1e-9, 1e-10 and with
     RK45 at 1e-8, and takes as "LSODA at equal accuracy" the loosest LSODA run whose final
     error against the reference is at most gts auto's;
  3. times, in --rounds interleaved rounds, Google Benchmark's BM_fl_auto_tol/T/n (auto at
     rtol 10^-n), BM_fl_dopri5_tol/1000/8 and BM_fl_dopri5_final (10 s) and the SciPy runs
     (medians, CPU);
  4. writes results/bench_long.md.
Exit status: 0 ok; 1 a final state is off the reference by more than 1e-6; 2 bad usage.

Usage: /usr/bin/python3 benches/long_horizon.py [BUILD_DIR] [--rounds N] [--out FILE]
           [--no-write]
"""
import argparse
import datetime
import json
import math
import os
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import peer_scipy  # noqa: E402

T_LONG = 1000.0
T_SHORT = 10.0
GTS_RTOLS = (1e-8, 1e-9, 1e-10)
PEER_RUNS = (("LSODA", 1e-6), ("LSODA", 1e-7), ("LSODA", 1e-8), ("LSODA", 1e-9),
             ("LSODA", 1e-10), ("RK45", 1e-8))


def gts_bench(T, rtol):
    """The Google Benchmark of gts auto over T s at rtol (atol = rtol/100)."""
    if rtol == 1e-8 and T == T_SHORT:
        return "BM_fl_dopri5_final"  # the 10 s bench of results/bench.md (auto: no switch)
    return "BM_fl_auto_tol/%d/%d" % (T, round(-math.log10(rtol)))


DOPRI5_LONG = "BM_fl_dopri5_tol/1000/8"
GTS_BENCHES = [gts_bench(T, r) for T in (T_SHORT, T_LONG) for r in GTS_RTOLS] + [DOPRI5_LONG]


def fail(msg, code=2):
    print("long_horizon: " + msg, file=sys.stderr)
    sys.exit(code)


def run(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        fail("command failed (%d): %s\n%s" % (p.returncode, " ".join(cmd), p.stderr))
    return p.stdout


def gts_final(binary, t_final, method, rtol=1e-8, atol=None):
    cmd = [binary, "--print-final", "--case=fl", "--t-final=%g" % t_final,
           "--method=" + method, "--rtol=%g" % rtol,
           "--atol=%g" % (atol if atol is not None else rtol * 1e-2)]
    return json.loads(run(cmd))


def err(x, ref):
    return max(abs(a - b) for a, b in zip(x[:4], ref[:4]))


def gts_round(binary, samples):
    data = json.loads(run([binary, "--benchmark_filter=^(%s)$" % "|".join(GTS_BENCHES),
                           "--benchmark_repetitions=3", "--benchmark_min_time=0.2",
                           "--benchmark_format=json"]))
    to_us = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}
    for b in data["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        d = samples.setdefault(b["run_name"], {"cpu": [], "counters": {}})
        d["cpu"].append(b["cpu_time"] * to_us[b["time_unit"]])
        d["counters"] = {k: b[k] for k in ("steps", "rejected", "rhs_evals", "events",
                                           "steps_stiff") if k in b}


def peer_round(kw, runs, samples):
    d = samples.setdefault(json.dumps(kw, sort_keys=True), {"cpu": [], "info": None})
    for _ in range(runs):
        c0 = time.process_time()
        _, info = peer_scipy.simulate("fl", **kw)
        d["cpu"].append((time.process_time() - c0) * 1e6)
        d["info"] = info


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("build", nargs="?", default=os.path.join(REPO, "build"))
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--out", default=os.path.join(REPO, "results", "bench_long.md"))
    ap.add_argument("--no-write", action="store_true")
    a = ap.parse_args(argv)
    if a.rounds < 1:
        fail("--rounds must be at least 1")
    binary = os.path.join(a.build, "bench_simulate")
    if not os.access(binary, os.X_OK):
        fail("%s not found; build it: cmake --build %s --target bench_simulate" %
             (binary, a.build))
    command = " ".join(["/usr/bin/python3", "benches/long_horizon.py"] + argv)

    # --- accuracy against a tight reference, per horizon ----------------------------------
    acc = {}
    ok = True
    for T in (T_SHORT, T_LONG):
        ref = gts_final(binary, T, "dopri5", 1e-13, 1e-15)
        x_cross, _ = peer_scipy.simulate("fl", t_final=T, method="LSODA", rtol=1e-12,
                                         atol=1e-14)
        gts = {r: gts_final(binary, T, "auto", r) for r in GTS_RTOLS}
        gts_err = {r: err(v["x"], ref["x"]) for r, v in gts.items()}
        dp = gts_final(binary, T, "dopri5")
        peers = {}
        for method, rtol in PEER_RUNS:
            kw = dict(t_final=T, method=method, rtol=rtol, atol=rtol * 1e-2)
            x, info = peer_scipy.simulate("fl", **kw)
            peers[(method, rtol)] = (kw, err(x, ref["x"]), info)
        acc[T] = {"ref": ref, "cross": err(x_cross, ref["x"]), "gts": gts, "gts_err": gts_err,
                  "dopri5": dp, "dopri5_err": err(dp["x"], ref["x"]), "peers": peers}
        worst = max(list(gts_err.values()) + [p[1] for p in peers.values()])
        ok &= worst <= 1e-6
        print("t_final %g s: reference cross-check (LSODA rtol 1e-12) %.1e; errors: %s" %
              (T, acc[T]["cross"], ", ".join(
                  ["gts auto %g %.1e" % kv for kv in gts_err.items()] +
                  ["%s %g %.1e" % (m, r, p[1]) for (m, r), p in peers.items()])))

    # --- timings, interleaved -------------------------------------------------------------
    peer_kws = [p[0] for T in (T_SHORT, T_LONG) for p in acc[T]["peers"].values()]
    for kw in peer_kws:
        peer_scipy.simulate("fl", **kw)  # warm-up
    gs, ps = {}, {}
    for rnd in range(a.rounds):
        print("round %d/%d ..." % (rnd + 1, a.rounds), file=sys.stderr)
        gts_round(binary, gs)
        for kw in peer_kws:
            peer_round(kw, 2, ps)
    med = statistics.median
    g = {k: (med(v["cpu"]), v["counters"]) for k, v in gs.items()}
    p = {k: (med(v["cpu"]), v["info"]) for k, v in ps.items()}

    def peer_us(kw):
        return p[json.dumps(kw, sort_keys=True)][0]

    # Equal accuracy, both ways: (a) the cheapest LSODA run at least as accurate as gts auto at
    # rtol 1e-8; (b) the cheapest gts auto run at least as accurate as LSODA at rtol 1e-8.
    # The headline is the smaller ratio. (When no run qualifies: the most accurate one.)
    pairs = {}
    for T in (T_SHORT, T_LONG):
        e_g = acc[T]["gts_err"][1e-8]
        lsoda = [v for (m, r), v in acc[T]["peers"].items() if m == "LSODA"]
        fit = [v for v in lsoda if v[1] <= e_g]
        la = min(fit, key=lambda v: peer_us(v[0])) if fit else min(lsoda, key=lambda v: v[1])
        ra = peer_us(la[0]) / g[gts_bench(T, 1e-8)][0]
        e_l = acc[T]["peers"][("LSODA", 1e-8)][1]
        fit_g = [r for r in GTS_RTOLS if acc[T]["gts_err"][r] <= e_l]
        gb = (min(fit_g, key=lambda r: g[gts_bench(T, r)][0]) if fit_g else
              min(GTS_RTOLS, key=lambda r: acc[T]["gts_err"][r]))
        rb = peer_us(acc[T]["peers"][("LSODA", 1e-8)][0]) / g[gts_bench(T, gb)][0]
        pairs[T] = {"a": (la, ra), "b": (gb, rb), "ratio": min(ra, rb)}
    auto_us = g[gts_bench(T_LONG, 1e-8)][0]
    dp_us = g[DOPRI5_LONG][0]
    r_lsoda = pairs[T_LONG]["ratio"]
    r_dp = dp_us / auto_us
    e_auto, e_dp = acc[T_LONG]["gts_err"][1e-8], acc[T_LONG]["dopri5_err"]
    print("1000 s: gts auto %.0f us, gts dopri5 %.0f us (%.1fx); LSODA at equal accuracy: "
          "%.0fx (a) and %.0fx (b)" % (auto_us, dp_us, r_dp, pairs[T_LONG]["a"][1],
                                       pairs[T_LONG]["b"][1]))
    if not ok:
        print("long_horizon: FAILED: a final state is more than 1e-6 off the reference",
              file=sys.stderr)
        return 1
    if a.no_write:
        return 0

    L = []
    L.append("# Performance: the long horizon, 1000 s of the paper step (gts vs SciPy LSODA)")
    L.append("")
    L.append("Generated by `%s` on %s (UTC). Do not edit by hand; rerun the command." %
             (command, datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M")))
    L.append("")
    (la, ra), (gb, rb) = pairs[T_LONG]["a"], pairs[T_LONG]["b"]
    L.append("**Headline (1000 s, final state, CPU medians):** gts `auto` (rtol 1e-8) %.0f µs. "
             "SciPy LSODA at equal accuracy is **%.0f× slower** (goal ≥ 20×: %s): %.0f× against "
             "the cheapest LSODA run at least as accurate as gts (rtol %g), %.0f× against LSODA "
             "at rtol 1e-8 with gts tightened to match it (rtol %g). Explicit DOPRI5 alone: "
             "%.0f µs, **%.1f×** slower than `auto` (goal ≥ 5×: %s) at equal accuracy (final "
             "errors %.1e auto, %.1e DOPRI5)." %
             (auto_us, r_lsoda, "met" if r_lsoda >= 20 else "NOT met", ra, la[0]["rtol"], rb,
              gb, dp_us, r_dp,
              "met" if r_dp >= 5 and e_auto <= 2 * e_dp + 1e-12 else "NOT met", e_auto, e_dp))
    L.append("")
    L.append("## Case and method")
    L.append("")
    L.append("The FL case of `results/bench.md` (`problems/paper_fl_step_rho20.yaml`: Table I "
             "plant, hard deadzone, derived law with ϱ = 20, poles −3 ×4, x0 = (2, 0.5, 10, 1), "
             "r = 2) over 10 s and over 1000 s, final state only, rtol 1e-8, atol 1e-10. After "
             "about 10 s the loop rests in the gap; its Jacobian there has eigenvalues −10.4, "
             "−1.3, −0.24 s⁻¹, so an explicit method's step is capped near 3.25/10.4 s by "
             "stability, not accuracy. gts `auto` (the default `simulation.method`) runs "
             "DOPRI5 and, once Hairer's stiffness test fires 15 times, RODAS4 (L-stable "
             "Rosenbrock, order 4(3), Jacobian by forward differences), with the same events, "
             "time stops and dense form for the observers; it returns to DOPRI5 when accuracy "
             "holds the step below the explicit bound again. SciPy: `solve_ivp` with a "
             "plain-Python scalar right-hand side (`benches/peer_scipy.py`), mode-locked with "
             "terminal events like gts; LSODA (Adams/BDF with its own stiffness switching) is "
             "SciPy's fastest set-up here, RK45 is the same pair as gts' DOPRI5.")
    L.append("")
    L.append("Accuracy: max |Δ| over the four plant states at t_final against a reference run "
             "(gts DOPRI5, rtol 1e-13, atol 1e-15), itself cross-checked by SciPy LSODA at "
             "rtol 1e-12: %.1e (10 s), %.1e (1000 s). Equal accuracy is taken both ways, and "
             "the headline is the smaller ratio: (a) the cheapest LSODA run (rtol 1e-6 … 1e-10, "
             "atol = rtol/100) whose error is at most gts auto's at rtol 1e-8; (b) the cheapest "
             "gts auto run (rtol 1e-8, 1e-9, 1e-10) whose error is at most LSODA's at rtol 1e-8." %
             (acc[T_SHORT]["cross"], acc[T_LONG]["cross"]))
    L.append("")
    L.append("## Results (CPU medians over %d rounds × 3 repetitions (gts) / 2 runs (SciPy))" %
             a.rounds)
    L.append("")
    L.append("| t_final | run | CPU [µs] | vs gts auto 1e-8 | steps (stiff) | rhs evals | "
             "events | error vs reference |")
    L.append("|---:|---|---:|---:|---:|---:|---:|---:|")
    for T in (T_SHORT, T_LONG):
        base = g[gts_bench(T, 1e-8)][0]
        for r in GTS_RTOLS:
            us, c = g[gts_bench(T, r)]
            mark = " (b)" if r == pairs[T]["b"][0] and r != 1e-8 else ""
            L.append("| %g s | gts auto rtol %g%s | %.1f | %s | %d (%d) | %d | %d | %.1e |" %
                     (T, r, mark, us, "1" if r == 1e-8 else "%.2f×" % (us / base), c["steps"],
                      c.get("steps_stiff", 0), c["rhs_evals"], c["events"],
                      acc[T]["gts_err"][r]))
        if T == T_LONG:
            us, c = g[DOPRI5_LONG]
            L.append("| %g s | gts dopri5 (explicit only) rtol 1e-08 | %.1f | %.1f× | %d | %d | "
                     "%d | %.1e |" % (T, us, us / base, c["steps"], c["rhs_evals"], c["events"],
                                      acc[T]["dopri5_err"]))
        for (m, r), (kw, e, info) in acc[T]["peers"].items():
            mark = " (a)" if kw is pairs[T]["a"][0][0] else ""
            L.append("| %g s | SciPy %s rtol %g%s | %.0f | %.0f× | %d | %d | %d | %.1e |" %
                     (T, m, r, mark, peer_us(kw), peer_us(kw) / base, info["steps"],
                      info["nfev"], info["events"], e))
    L.append("")
    L.append("(a), (b): the runs of the two equal-accuracy comparisons. At 10 s: %.0f× (a) and "
             "%.0f× (b)." % (pairs[T_SHORT]["a"][1], pairs[T_SHORT]["b"][1]))
    L.append("")
    L.append("At 10 s the loop is still moving and `auto` never switches: it is DOPRI5, bit for "
             "bit (tests/test_stiff_switching.cpp). At 1000 s explicit DOPRI5 spends %d of its "
             "steps holding still; `auto` takes %d steps, %d of them RODAS4." %
             (g[DOPRI5_LONG][1]["steps"], g[gts_bench(T_LONG, 1e-8)][1]["steps"],
              g[gts_bench(T_LONG, 1e-8)][1].get("steps_stiff", 0)))
    L.append("")
    with open(a.out, "w") as f:
        f.write("\n".join(L))
    print("wrote %s" % a.out, file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
