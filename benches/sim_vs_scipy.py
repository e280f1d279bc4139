#!/usr/bin/python3
"""gts vs SciPy on one 10 s paper-step simulation (issue 2, "Performance").

Builds nothing. Given the build directory it
  1. runs BUILD/bench_simulate (Google Benchmark, JSON output) --rounds times with
     --repetitions each, and after each round times the SciPy peer
     (benches/peer_scipy.py, imported in-process, one warm-up run first) --peer-runs
     times per case, so that both codes are sampled across the same stretch of time on a
     shared machine; medians are taken over all repetitions / runs (wall clock and CPU);
  2. prints both medians and their ratio (SciPy time / gts time);
  3. checks that the final states of gts (`bench_simulate --print-final`) and of the peer
     agree to 1e-6 (max abs over the four plant states) for the FL and the PD case, and
     reports both codes' error against a tight-tolerance reference;
  4. runs the allocation check (`bench_simulate --check-alloc`, and valgrind malloc
     totals at two tolerances when valgrind is installed);
  5. writes results/bench.md (machine, command, medians, ratios, state differences, date).
Exit status: 0 ok; 1 final states disagree, the bench's in-code problem differs from
the problem file, or a per-step allocation was found (results/bench.md is then not
written); 2 bad usage / missing binary.

Usage: /usr/bin/python3 benches/sim_vs_scipy.py [BUILD_DIR] [--rounds N] [--repetitions N]
           [--min-time S] [--peer-runs N] [--out FILE] [--no-write] [--no-valgrind]
"""
import argparse
import datetime
import json
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import peer_scipy  # noqa: E402

STATE_TOL = 1e-6
STATE_NAMES = ["theta_l", "omega_l", "theta_m", "omega_m"]

# (gts benchmark, peer call, what is compared)
PAIRS = [
    ("BM_fl_dopri5_final", dict(controller="fl"),
     "FL, final state only (gts simulate() with output_dt = t_final, incl. its "
     "torque-peak tracking per step; SciPy without t_eval)"),
    ("BM_fl_dopri5_kernel", dict(controller="fl"),
     "FL, bare kernel (integrate_dopri5, no recording, no torque-peak tracking) vs the same "
     "SciPy run"),
    ("BM_fl_dopri5_record_1ms", dict(controller="fl", output_dt=1e-3),
     "FL, trajectory every 1 ms (gts records t, ref, tau, x; SciPy t_eval gives x only)"),
    ("BM_pd_dopri5_final", dict(controller="pd"),
     "PD (25), final state only"),
]


def fail(msg, code=2):
    print("sim_vs_scipy: " + msg, file=sys.stderr)
    sys.exit(code)


def run(cmd, check=True):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if check and p.returncode != 0:
        fail("command failed (%d): %s\n%s" % (p.returncode, " ".join(cmd), p.stderr), 2)
    return p


def machine_info(build):
    cpu = "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    cache = {}
    try:
        with open(os.path.join(build, "CMakeCache.txt")) as f:
            for line in f:
                m = re.match(r"^([A-Za-z_]+):[A-Z]+=(.*)$", line.strip())
                if m:
                    cache[m.group(1)] = m.group(2)
    except OSError:
        pass
    cxx = cache.get("CMAKE_CXX_COMPILER", "c++")
    try:
        cxx_version = run([cxx, "--version"], check=False).stdout.splitlines()[0]
    except (OSError, IndexError):
        cxx_version = cxx
    build_type = cache.get("CMAKE_BUILD_TYPE", "?")
    flags = (cache.get("CMAKE_CXX_FLAGS", "") + " " +
             cache.get("CMAKE_CXX_FLAGS_" + build_type.upper(), "")).strip()
    import numpy
    import scipy
    return {
        "nproc": os.cpu_count(),
        "cpu": cpu,
        "cxx": cxx_version,
        "build_type": build_type,
        "flags": flags,
        "python": platform.python_version(),
        "numpy": numpy.__version__,
        "scipy": scipy.__version__,
        "kernel": platform.release(),
    }


def loadavg():
    try:
        return " ".join(open("/proc/loadavg").read().split()[:3])
    except OSError:
        return "?"


def gts_final(binary, case, rtol=None, atol=None):
    cmd = [binary, "--print-final", "--case=" + case]
    if rtol:
        cmd.append("--rtol=%g" % rtol)
    if atol:
        cmd.append("--atol=%g" % atol)
    return json.loads(run(cmd).stdout)


def gts_benchmarks_round(binary, repetitions, min_time, samples):
    """One run of the Google Benchmark binary; appends each repetition's times (µs) to
    samples[name] = {"real": [...], "cpu": [...], "counters": {...}}."""
    cmd = [binary, "--benchmark_repetitions=%d" % repetitions,
           "--benchmark_min_time=%g" % min_time, "--benchmark_format=json"]
    data = json.loads(run(cmd).stdout)
    to_us = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}
    for b in data["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue  # per-repetition rows only; medians are taken over all rounds
        f = to_us[b["time_unit"]]
        d = samples.setdefault(b["run_name"], {"real": [], "cpu": [], "counters": {}})
        d["real"].append(b["real_time"] * f)
        d["cpu"].append(b["cpu_time"] * f)
        d["counters"] = {k: b[k] for k in ("steps", "rejected", "rhs_evals", "events",
                                           "heap_allocs") if k in b}
    return data.get("context", {}), " ".join(cmd)


def time_peer_round(kw, runs, samples):
    """Times `runs` in-process peer runs; appends wall and CPU times (µs)."""
    d = samples.setdefault(json.dumps(kw, sort_keys=True), {"wall": [], "cpu": [],
                                                            "info": None})
    for _ in range(runs):
        w0, c0 = time.perf_counter(), time.process_time()
        _, info = peer_scipy.simulate(**kw)
        d["cpu"].append((time.process_time() - c0) * 1e6)
        d["wall"].append((time.perf_counter() - w0) * 1e6)
        d["info"] = info


def max_abs_diff(a, b, n=4):
    return max(abs(float(a[i]) - float(b[i])) for i in range(n))


def valgrind_allocs(binary, case, rtol):
    p = run(["valgrind", "--tool=memcheck", binary, "--print-final", "--no-file-check",
             "--case=" + case, "--rtol=%g" % rtol], check=False)
    m = re.search(r"total heap usage: ([\d,]+) allocs", p.stderr)
    res = json.loads(p.stdout) if p.returncode == 0 else {}
    return (int(m.group(1).replace(",", "")) if m else None), res.get("steps_accepted")


PROFILE_GROUPS = [
    ("RHS: libm exp / log1p (T_s, ι, λ of the law)", re.compile(r"exp|log1p")),
    ("RHS: law and plant arithmetic", re.compile(
        r"controller_torque|dead_smooth|dead_piece|iota|lambda|fl_|ClosedLoop::rhs|"
        r"Reference|plant_rhs|closed_loop_rhs")),
    ("integrator: step-size control (libm pow)", re.compile(r"pow")),
    ("integrator: stages, error norm, dense output, events", re.compile(
        r"integrate_dopri5|Dopri5Dense|Dopri5Run")),
]


def perf_profile(binary):
    """Share of the FL kernel's time per group of symbols (perf record), or None."""
    if not shutil.which("perf"):
        return None
    data = os.path.join(os.path.dirname(os.path.abspath(binary)), "sim_vs_scipy.perf.data")
    cmd = ["perf", "record", "-q", "-o", data, "--", binary,
           "--benchmark_filter=^BM_fl_dopri5_kernel$", "--benchmark_min_time=1"]
    if run(cmd, check=False).returncode != 0:
        return None
    rep = run(["perf", "report", "-i", data, "--no-children", "--stdio", "--sort=symbol",
               "-g", "none"], check=False)
    try:
        os.remove(data)
    except OSError:
        pass
    if rep.returncode != 0:
        return None
    shares = {name: 0.0 for name, _ in PROFILE_GROUPS}
    shares["other (benchmark loop, kernel, start-up)"] = 0.0
    for line in rep.stdout.splitlines():
        m = re.match(r"^\s+([\d.]+)%\s+\[[.k]\]\s+(.+?)\s*$", line)
        if not m:
            continue
        pct, sym = float(m.group(1)), m.group(2)
        for name, rx in PROFILE_GROUPS:
            if rx.search(sym) and not (name.startswith("RHS: libm") and "pow" in sym):
                shares[name] += pct
                break
        else:
            shares["other (benchmark loop, kernel, start-up)"] += pct
    return " ".join(cmd[:-2] + [cmd[-2], cmd[-1]]).replace(data, "FILE"), shares


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("build", nargs="?", default=os.path.join(REPO, "build"))
    ap.add_argument("--rounds", type=int, default=5,
                    help="rounds; each runs the gts benchmarks, then the SciPy peer")
    ap.add_argument("--repetitions", type=int, default=3,
                    help="Google Benchmark repetitions per round")
    ap.add_argument("--min-time", type=float, default=0.2,
                    help="Google Benchmark min time per repetition [s]")
    ap.add_argument("--peer-runs", type=int, default=3,
                    help="timed SciPy runs per case per round")
    ap.add_argument("--out", default=os.path.join(REPO, "results", "bench.md"))
    ap.add_argument("--no-write", action="store_true")
    ap.add_argument("--no-valgrind", action="store_true")
    a = ap.parse_args(argv)
    if a.rounds < 1 or a.repetitions < 1 or a.peer_runs < 1 or \
            a.rounds * a.repetitions < 5 or a.rounds * a.peer_runs < 5:
        fail("need at least 5 gts repetitions and 5 SciPy runs in all "
             "(--rounds × --repetitions, --rounds × --peer-runs)")
    binary = os.path.join(a.build, "bench_simulate")
    if not os.access(binary, os.X_OK):
        fail("%s not found; build it: cmake --build %s --target bench_simulate" %
             (binary, a.build))
    command = " ".join(["/usr/bin/python3", "benches/sim_vs_scipy.py"] + argv)
    load_before = loadavg()
    ok = True

    # --- final states -------------------------------------------------------------------
    print("final states (t = 10 s, rtol %g, atol %g)" % (peer_scipy.RTOL, peer_scipy.ATOL))
    finals = {}
    for case in ("fl", "pd"):
        g = gts_final(binary, case)
        if g["status"] != "ok":
            fail("gts run %s: status %s" % (case, g["status"]), 1)
        if g["problem_file_match"] is not True:
            print("  %s: the bench's in-code problem and %s (t_final = output_dt = 10 s) "
                  "end in different states" % (case, g["problem_file"]))
            ok = False
        x_peer, info = peer_scipy.simulate(case)
        x_kinks, _ = peer_scipy.simulate(case, mode_locked=False)
        # Tight references from both codes (rtol 1e-12, atol 1e-14): they cross-check each
        # other and give each rtol-1e-8 run's actual error.
        g_ref = gts_final(binary, case, 1e-12, 1e-14)
        x_peer_ref, _ = peer_scipy.simulate(case, rtol=1e-12, atol=1e-14)
        d = max_abs_diff(g["x"], x_peer)
        finals[case] = {
            "gts": g, "peer": [float(v) for v in x_peer], "peer_info": info,
            "diff": d, "diff_across_kinks": max_abs_diff(g["x"], x_kinks),
            "ref_diff": max_abs_diff(g_ref["x"], x_peer_ref),
            "err_gts": max_abs_diff(g["x"], g_ref["x"]),
            "err_peer": max_abs_diff(x_peer, g_ref["x"]),
        }
        agree = d <= STATE_TOL
        ok &= agree
        print("  %s  gts   %s" % (case, " ".join("%.12f" % v for v in g["x"][:4])))
        print("  %s  scipy %s" % (case, " ".join("%.12f" % v for v in x_peer[:4])))
        print("  %s  max |diff| = %.3e (tol %g): %s" % (case, d, STATE_TOL,
                                                      "agree" if agree else "DISAGREE"))

    # --- allocation checks -------------------------------------------------------------
    p = run([binary, "--check-alloc"], check=False)
    alloc_table = p.stdout.rstrip()
    alloc_ok = p.returncode == 0
    ok &= alloc_ok
    print(alloc_table)
    vg_rows = []
    if not a.no_valgrind and shutil.which("valgrind"):
        for case in ("fl", "pd"):
            for rtol in (1e-6, 1e-10):
                n, steps = valgrind_allocs(binary, case, rtol)
                vg_rows.append((case, rtol, steps, n))
        for case in ("fl", "pd"):
            counts = {r[3] for r in vg_rows if r[0] == case}
            if None in counts or len(counts) != 1:
                ok = False
                alloc_ok = False
        print("valgrind malloc totals (case, rtol, steps, allocs): %s" % vg_rows)

    # --- timings: rounds interleave gts and SciPy samples (shared machine) ----------------
    peer_kws = [kw for _, kw, _ in PAIRS] + [dict(controller="fl", mode_locked=False)]
    for kw in peer_kws:
        peer_scipy.simulate(**kw)  # warm-up (imports, first-call caches)
    gts_s, peer_s = {}, {}
    context, gb_cmd = {}, ""
    for rnd in range(a.rounds):
        print("round %d/%d: %s (%d repetitions), SciPy peer (%d runs per case) ..." %
              (rnd + 1, a.rounds, binary, a.repetitions, a.peer_runs), file=sys.stderr)
        context, gb_cmd = gts_benchmarks_round(binary, a.repetitions, a.min_time, gts_s)
        for kw in peer_kws:
            time_peer_round(kw, a.peer_runs, peer_s)
    med = statistics.median
    gb = {name: {"real_us": med(d["real"]), "cpu_us": med(d["cpu"]), "n": len(d["real"]),
                 **d["counters"]} for name, d in gts_s.items()}
    peer = {k: (med(d["wall"]), med(d["cpu"]), d["info"], len(d["wall"]))
            for k, d in peer_s.items()}
    rows = []
    for bname, kw, what in PAIRS:
        pw, pc, info, _ = peer[json.dumps(kw, sort_keys=True)]
        g = gb[bname]
        rows.append({"bench": bname, "what": what, "kw": kw, "gts": g, "peer_wall_us": pw,
                     "peer_cpu_us": pc, "peer_info": info,
                     "ratio_wall": pw / g["real_us"], "ratio_cpu": pc / g["cpu_us"]})
        print("%-26s gts %10.1f us   scipy %10.1f us   ratio %7.1fx  (cpu: %.1fx)" %
              (bname, g["real_us"], pw, pw / g["real_us"], pc / g["cpu_us"]))
    kinks_w, kinks_c, kinks_info, _ = peer[json.dumps(peer_kws[-1], sort_keys=True)]
    print("%-26s %27s scipy %10.1f us   (no events, across the kinks)" %
          ("", "", kinks_w))
    profile = perf_profile(binary)
    if profile:
        print("perf profile of BM_fl_dopri5_kernel: %s" %
              ", ".join("%s %.0f%%" % kv for kv in profile[1].items()))
    load_after = loadavg()

    if not ok:
        print("sim_vs_scipy: FAILED (%s); %s not written" %
              ("final states / problem file, see above" if alloc_ok else "allocation check",
               a.out), file=sys.stderr)
        return 1
    if a.no_write:
        return 0
    write_report(a.out, machine_info(a.build), context, command, gb_cmd, gb, rows, finals,
                 alloc_table, vg_rows, (kinks_w, kinks_c, kinks_info), profile, load_before,
                 load_after, a)
    print("wrote %s" % a.out, file=sys.stderr)
    return 0


def write_report(path, m, context, command, gb_cmd, gb, rows, finals, alloc_table, vg_rows,
                 kinks, profile, load_before, load_after, a):
    head = rows[0]
    L = []
    L.append("# Performance: gts vs SciPy, one 10 s paper-step simulation")
    L.append("")
    L.append("Generated by `%s` on %s (UTC). Do not edit by hand; rerun the command." %
             (command, datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M")))
    L.append("")
    L.append("**Headline (FL, final state only): gts %.1f µs, SciPy %.0f µs, SciPy/gts = "
             "%.0f× (wall-clock medians; %.0f× on CPU time). Goal of issue 2: ≥ 100×: %s.**" %
             (head["gts"]["real_us"], head["peer_wall_us"], head["ratio_wall"],
              head["ratio_cpu"], "met" if head["ratio_wall"] >= 100 else "NOT met"))
    L.append("")
    L.append("## Verdict")
    L.append("")
    rhs_share = (sum(v for k, v in profile[1].items() if k.startswith("RHS"))
                 if profile else None)
    L.append("At equal tolerance gts is %.0f× (FL, final state), %.0f× (FL, bare kernel) and "
             "%.0f× (PD) faster than SciPy's `solve_ivp` running the same mode-locked "
             "algorithm with a scalar-Python right-hand side; with 1 ms trajectory recording "
             "the FL ratio is %.0f×, as gts also evaluates the law for τ at each of the "
             "10 001 samples, which SciPy's `t_eval` does not. The FL goal of 100× is %s "
             "on this machine." %
             (rows[0]["ratio_wall"], rows[1]["ratio_wall"], rows[3]["ratio_wall"],
              rows[2]["ratio_wall"], "met" if rows[0]["ratio_wall"] >= 100 else "not met"))
    L.append("")
    L.append("Why FL and PD differ: the FL right-hand side (the law's T_s, ι, λ, with 2 `exp` "
             "and 2 `log1p` per call) is %s of gts' FL kernel time, while SciPy's cost is "
             "mostly interpreter overhead that the law's transcendentals hardly change: "
             "time per RHS evaluation (run time / evaluations) is %.1f µs (PD) vs %.1f µs "
             "(FL) for SciPy but %.0f ns vs %.0f ns for gts." %
             ("%.0f %% (profile below)" % rhs_share if rhs_share is not None else
              "most (perf was not available for a profile)",
              rows[3]["peer_wall_us"] / rows[3]["peer_info"]["nfev"],
              rows[0]["peer_wall_us"] / rows[0]["peer_info"]["nfev"],
              1e3 * rows[3]["gts"]["real_us"] / rows[3]["gts"]["rhs_evals"],
              1e3 * rows[0]["gts"]["real_us"] / rows[0]["gts"]["rhs_evals"]))
    L.append("")
    L.append("## Case")
    L.append("")
    L.append("Table I plant with the hard deadzone (2) as the true plant; the feedback-"
             "linearising law derived from (14)–(16) (`ControllerType::fl`, see "
             "`src/control/fl_law.hpp`) with ϱ = 20 in the law, poles −3 ×4 "
             "(k = [81, 108, 54, 12], k_g = 81); x0 = (2, 0.5, 10, 1); step r = 2 from t = 0; "
             "t ∈ [0, 10] s (`problems/paper_fl_step_rho20.yaml`). Both codes use "
             "Dormand–Prince 5(4) with rtol = 1e-8 and atol = 1e-10 (the problem file's "
             "pair) and the same RMS error norm over the same 6-component state (gts' "
             "loop state: the two observer states are constant for FL/PD). Both integrate "
             "mode-locked: the active piece of (2) is frozen and the integration stops at "
             "located events θ = α_r, θ = −α_l (gts: dense output + Illinois; SciPy: "
             "`solve_ivp` terminal events, restarted with the new piece). The PD case is "
             "the law (25), kp = 0.5, kd = 0.05, on the same 10 s horizon. The bench "
             "builds both problems in code; this run checked that loading the embedded "
             "`problems/paper_fl_step_rho20.yaml` and `problems/paper_pd_step.yaml` (with "
             "t_final and output_dt set to 10 s) gives bit-identical final states.")
    L.append("")
    L.append("## Machine")
    L.append("")
    L.append("| | |")
    L.append("|---|---|")
    L.append("| CPU | %s (`nproc` = %s; Google Benchmark: %s CPUs at %s MHz) |" %
             (m["cpu"], m["nproc"], context.get("num_cpus", "?"),
              context.get("mhz_per_cpu", "?")))
    L.append("| kernel | Linux %s |" % m["kernel"])
    L.append("| compiler | %s, `CMAKE_BUILD_TYPE=%s`, flags `%s` |" %
             (m["cxx"], m["build_type"], m["flags"]))
    L.append("| Google Benchmark | library build type reported: %s (the Debian package; it "
             "does not affect the timed code, which is ours, built as above) |" %
             context.get("library_build_type", "?"))
    L.append("| Python | %s, NumPy %s, SciPy %s |" % (m["python"], m["numpy"], m["scipy"]))
    L.append("| load average | %s before, %s after (shared machine) |" %
             (load_before, load_after))
    L.append("")
    L.append("## Commands")
    L.append("")
    L.append("- driver: `%s`" % command)
    L.append("- gts: `%s`, run %d times (rounds); medians over the %d×%d repetitions" %
             (gb_cmd.replace(REPO + "/", ""), a.rounds, a.rounds, a.repetitions))
    L.append("- SciPy: `peer_scipy.simulate(...)` in-process, one warm-up run per case, then "
             "%d timed runs per case after each gts round; medians over the %d runs "
             "(`time.perf_counter`, `time.process_time`)" %
             (a.peer_runs, a.rounds * a.peer_runs))
    L.append("")
    L.append("## gts vs SciPy (medians)")
    L.append("")
    L.append("| case | gts wall [µs] | gts CPU [µs] | SciPy wall [µs] | SciPy CPU [µs] | "
             "SciPy/gts wall | SciPy/gts CPU | gts steps / rhs evals | SciPy steps / rhs evals |")
    L.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        g = r["gts"]
        ps = r["peer_info"].get("steps")
        L.append("| %s | %.1f | %.1f | %.0f | %.0f | **%.0f×** | %.0f× | %d / %d | %s / %d |" %
                 (r["what"], g["real_us"], g["cpu_us"], r["peer_wall_us"], r["peer_cpu_us"],
                  r["ratio_wall"], r["ratio_cpu"], g.get("steps", 0), g.get("rhs_evals", 0),
                  "–" if ps is None else ps, r["peer_info"]["nfev"]))
    kw, kc, ki = kinks
    L.append("")
    L.append("For information: SciPy integrating straight across the kinks (hard deadzone "
             "evaluated directly, no events, one `solve_ivp` call) is SciPy's fastest "
             "configuration here: %.0f µs wall, %d rhs evals, i.e. %.0f× gts' FL "
             "final-state time; its final state is %.1e from gts' (FL), less accurate than "
             "the mode-locked run, and it is not the same algorithm." %
             (kw, ki["nfev"], kw / head["gts"]["real_us"], finals["fl"]["diff_across_kinks"]))
    L.append("")
    L.append("## All gts benchmarks (medians of %d repetitions)" % (a.rounds * a.repetitions))
    L.append("")
    L.append("| benchmark | wall [µs] | CPU [µs] | steps | rejected | rhs evals | events | "
             "heap allocs / run |")
    L.append("|---|---:|---:|---:|---:|---:|---:|---:|")
    for name, g in gb.items():
        def c(k):
            return "%d" % g[k] if k in g else "–"
        L.append("| %s | %.3f | %.3f | %s | %s | %s | %s | %s |" %
                 (name, g["real_us"], g["cpu_us"], c("steps"), c("rejected"), c("rhs_evals"),
                  c("events"), c("heap_allocs")))
    L.append("")
    if profile:
        L.append("### Where the time goes (FL kernel)")
        L.append("")
        L.append("`%s`, symbols grouped:" % profile[0])
        L.append("")
        L.append("| part | share of samples |")
        L.append("|---|---:|")
        for name, pct in profile[1].items():
            L.append("| %s | %.0f %% |" % (name, pct))
        L.append("")
        rhs = sum(v for k, v in profile[1].items() if k.startswith("RHS"))
        L.append("The right-hand side (the FL law's T_s, ι, λ: 2 `exp` and 2 `log1p` per "
                 "call, and the plant) takes %.0f %% of the kernel; even a free integrator "
                 "would make the FL run only %.2f× faster. (`BM_fl_rhs`, one isolated RHS "
                 "call, is cheaper than an in-loop call: it cycles 8 fixed states.)" %
                 (rhs, 100.0 / max(1.0, 100.0 - sum(v for k, v in profile[1].items()
                                                    if k.startswith("integrator")))))
        L.append("")
    L.append("## Final states (t = 10 s)")
    L.append("")
    L.append("| case | code | θ_l | ω_l | θ_m | ω_m |")
    L.append("|---|---|---:|---:|---:|---:|")
    for case, f in finals.items():
        L.append("| %s | gts | %s |" % (case, " | ".join("%.12g" % v for v in f["gts"]["x"][:4])))
        L.append("| %s | SciPy | %s |" % (case, " | ".join("%.12g" % v for v in f["peer"][:4])))
    L.append("")
    L.append("| case | max abs diff gts–SciPy (tol %g) | gts error | SciPy error | "
             "gts vs SciPy at rtol 1e-12 |" % STATE_TOL)
    L.append("|---|---:|---:|---:|---:|")
    for case, f in finals.items():
        L.append("| %s | %.2e (%s) | %.2e | %.2e | %.2e |" %
                 (case, f["diff"], "agree" if f["diff"] <= STATE_TOL else "DISAGREE",
                  f["err_gts"], f["err_peer"], f["ref_diff"]))
    L.append("")
    f = finals["fl"]
    more = f["err_gts"] < f["err_peer"]
    L.append("Errors are max abs over the four plant states against gts at rtol = 1e-12, "
             "atol = 1e-14; the last column is that reference against SciPy at the same "
             "tight tolerances (an independent check of the reference). At the same rtol gts "
             "takes %d steps and SciPy %s on the FL case (gts' PI step controller with "
             "Hairer & Wanner's DOPRI5 defaults, beta = 0.04, against SciPy's plain "
             "one); gts' final-state error is %s SciPy's (%.1e vs %.1e). The ratios "
             "above are at equal tolerance, not at equal accuracy." %
             (rows[0]["gts"].get("steps", 0), f["peer_info"].get("steps"),
              "smaller than" if more else "not smaller than", f["err_gts"], f["err_peer"]))
    L.append("")
    L.append("## Heap allocation per step")
    L.append("")
    L.append("`bench_simulate --check-alloc` replaces the global `operator new` with a "
             "counting one and counts calls during whole runs at three tolerances:")
    L.append("")
    L.append("```")
    L.append(alloc_table)
    L.append("```")
    L.append("")
    L.append("The kernel (`integrate_dopri5` on `ClosedLoop`) makes no allocation at all; "
             "`simulate()` makes a fixed number (pole list copy, the four reserved output "
             "vectors, the doubling growth of its contact-event list), the same at every "
             "step count in the table. The Google Benchmark counter `heap allocs / run` "
             "above shows the same per timed run. (The RK4 path of `simulate()` does not "
             "reserve its output vectors: %s allocations with 1 ms recording, from their "
             "geometric growth — O(log n) in the number of samples, not per step.)" %
             ("%d" % gb["BM_fl_rk4_record_1ms"]["heap_allocs"]
              if "heap_allocs" in gb.get("BM_fl_rk4_record_1ms", {}) else "a few"))
    if vg_rows:
        L.append("")
        L.append("Cross-check with valgrind (malloc level, so it also sees allocations that "
                 "bypass `operator new`, e.g. Eigen's): total heap allocations of the whole "
                 "process `bench_simulate --print-final --no-file-check` (case, rtol → accepted steps: "
                 "allocs): " + "; ".join("%s, %g → %s steps: %s" % r for r in vg_rows) +
                 ". Equal totals at different step counts: no per-step allocation.")
    L.append("")
    L.append("## How to rerun")
    L.append("")
    L.append("On a machine with the project's Debian packages (`scripts/install-deps.sh`): "
             "`cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build "
             "--target bench_simulate -j2`, then `/usr/bin/python3 benches/sim_vs_scipy.py "
             "build` (options: `--rounds N`, `--repetitions N`, `--min-time S`, `--peer-runs N`, "
             "`--no-write`, `--no-valgrind`). It rewrites this file, printing the same "
             "figures on stdout, and exits 1 (writing nothing) if the final states differ "
             "by more than 1e-6, the in-code case differs from the problem file, or the "
             "allocation check fails. The benchmarks alone: "
             "`build/bench_simulate` (Google Benchmark flags apply); the final state: "
             "`build/bench_simulate --print-final [--case=fl|pd] [--rtol=X] [--atol=X]`; "
             "the peer alone: `/usr/bin/python3 benches/peer_scipy.py [--case pd] "
             "[--across-kinks] [--output-dt 0.001]`. Timings on a shared machine vary "
             "with its load (recorded above); compare ratios from one run, not across runs.")
    L.append("")
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(L))
    os.replace(tmp, path)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
