#!/usr/bin/env python3
"""Markdown tables of results/tuning/ (written by studies/tuning_equilibrium.sh)."""
import json
import os
import sys

root = sys.argv[1] if len(sys.argv) > 1 else "results/tuning"


def load(rel):
    p = os.path.join(root, rel)
    return json.load(open(p)) if os.path.exists(p) else None


def g(v, fmt="%.3g"):
    return "—" if v is None else fmt % v


def poles(d):
    out = []
    for z in d["poles"]:
        if z["im"] > 0:
            out.append("%.3f±%.3fi" % (z["re"], z["im"]))
        elif z["im"] == 0:
            out.append("%.3f" % z["re"])
    return ", ".join(out)


print("## Paper scenario: tuned designs against the paper's\n")
print("| design | status | ρ | poles | worst-case steady-state error [rad] | × better than paper | torque peak [N·m] | settling [s] | rest decay [1/s] | contact decay [1/s] | final error at 10 s [rad] | long run: final error [rad], limit cycle |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
main = load("report.json")
base = main["baseline"] if main else None
rows = []
if base:
    rows.append(("paper (−3 ×4, ϱ = 20)", "—", base, None))
rho2 = load("paper_rho2/metrics.json")
RUNS = [("tuned, NLopt (tune_paper_equilibrium)", "report.json"), ("tuned, Ipopt (tune_paper_equilibrium)", "ipopt/report.json"),
        ("Ipopt, 4 starts", "ipopt_multistart4/report.json"),
        ("NLopt without the polish (COBYLA, 4 starts)", "no_polish/report.json"),
        ("Ipopt from ISRES's best (1 start)", "ipopt_from_isres/report.json"),
        ("margins, NLopt (tune_paper_margins)", "margins/report.json"),
        ("margins, Ipopt (tune_paper_margins)", "margins_ipopt/report.json"),
        ("margins, contact_decay_rate ≥ 0.001, Ipopt", "contact_0.001/report.json"),
        ("margins, contact_decay_rate ≥ 0, Ipopt", "contact_0/report.json"),
        ("margins box, rest ≥ 0.001, contact ≥ 0, NLopt (edge)", "edge/report.json"),
        ("tail_motion formulation (sessions 2–3), NLopt", "tail_motion/nlopt/report.json"),
        ("bare spec (no rest conditions), NLopt", "bare_spec/report.json")]
for name, rel in RUNS:
    r = load(rel)
    if r:
        rows.append((name, r["status"], r["tuned"], r))
for name, status, e, r in rows:
    m = e["metrics"]
    rc = r["rest_check"] if r else None
    ratio = base["objective"] / e["objective"] if base and e["objective"] else None
    print("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
        name, status, g(e["design"]["rho"], "%.4g"), poles(e["design"]), g(m["steady_state_error_worst"], "%.5g"),
        g(ratio, "%.1f"), g(m["torque_peak"]), g(m["settling_time"]), g(m["rest_decay_rate"]),
        g(m.get("contact_decay_rate")), g(m["final_error"]),
        ("%s, %s" % (g(rc["final_error"]), "yes" if rc["limit_cycle"] else "no")) if rc else "—"))
if rho2:
    print("| paper (−3 ×4, ϱ = 2), gts simulate | %s | 2 | −3 ×4 | %s | %s | %s | %s | — | — | %s | — |" % (
        rho2["status"], g(rho2["steady_state_error_worst"]),
        g(base["objective"] / rho2["steady_state_error_worst"], "%.2f") if base else "—",
        g(rho2["torque_peak"]), g(rho2["settling_time"]), g(abs(rho2["final_error"]))))
print()
for name, rel in RUNS:
    r = load(rel)
    if r:
        print("- %s: %s, %d iterations, %d evaluations, %.1f s wall, seed %d; %s" % (
            name, r["solver"]["description"], r["iterations"], r["evaluations"], r["wall_time"], r["seed"], r["message"] or "ok"))
print()

for rel, title in [("pareto/report.json", "tune_paper"), ("pareto_rest_2s/report.json", "tune_paper with rest_decay_rate ≥ 0.5 1/s")]:
  par = load(rel)
  if par:
    print("## Pareto front: %s (torque-peak ε-constraint, %d levels, %.1f s, %s evaluations)\n" % (
        title, par["levels"], par["wall_time"], par.get("evaluations", "?")))
    po = par.get("payoff")
    if po:
        lt, ob = po["least_torque_peak"], po["optimum_of_objective"]
        print("payoff table: least torque peak %s N·m (%s); optimum %s rad at a torque peak of %s N·m (%s); levels %s … %s N·m; %d of %d points non-dominated\n" % (
            g(lt["torque_peak"]), lt["status"], g(ob["objective"]), g(ob["torque_peak"]), ob["status"],
            g(po["torque_lo"]), g(po["torque_hi"]), par["non_dominated"], par["levels"]))
    print("| torque limit [N·m] | status | torque peak [N·m] | worst-case steady-state error [rad] | settling [s] | rest decay [1/s] | contact decay [1/s] | on the front | file |")
    print("|---|---|---|---|---|---|---|---|---|")
    for q in par["points"]:
        m = q["result"]["metrics"]
        print("| %.4g | %s | %s | %s | %s | %s | %s | %s | %s |" % (q["torque_limit"], q["status"], g(m["torque_peak"]),
              g(m["steady_state_error_worst"]), g(m["settling_time"]), g(m["rest_decay_rate"]), g(m.get("contact_decay_rate")),
              "no" if q["dominated"] else "yes", q["file"]))
    print()

for rel, nominal in [("robust/report.json", "tune_paper_margins' design"),
                     ("robust_vs_shipped/report.json", "tune_paper's design")]:
    rob = load(rel)
    if not rob:
        continue
    print("## Robust against nominal design under wear (%s; tune_robust scenarios; law on the nominal plant)\n" % rel)
    print("robust: status %s, ρ = %.4g, poles %s; nominal (%s): ρ = %.4g, poles %s\n" % (
        rob["status"], rob["tuned"]["design"]["rho"], poles(rob["tuned"]["design"]), nominal,
        rob["baseline"]["design"]["rho"], poles(rob["baseline"]["design"])))
    print("| scenario | robust: ss error [rad] | torque [N·m] | settling [s] | contact decay [1/s] | rest decay [1/s] | nominal design: ss error [rad] | torque [N·m] | settling [s] | contact decay [1/s] | rest decay [1/s] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for a, b in zip(rob["tuned"]["scenarios"], rob["baseline"]["scenarios"]):
        ma, mb = a["metrics"], b["metrics"]
        print("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            a["name"], g(ma["steady_state_error_worst"]), g(ma["torque_peak"]), g(ma["settling_time"]),
            g(ma["contact_decay_rate"]), g(ma["rest_decay_rate"]), g(mb["steady_state_error_worst"]), g(mb["torque_peak"]),
            g(mb["settling_time"]), g(mb["contact_decay_rate"]), g(mb["rest_decay_rate"])))
    print("| **worst case** | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % tuple(
        g(e["metrics"][k]) for e in (rob["tuned"], rob["baseline"]) for k in
        ["steady_state_error_worst", "torque_peak", "settling_time", "contact_decay_rate", "rest_decay_rate"]))
    print("\nrobust design feasible for the robust spec: %s; nominal design: %s; %.1f s, %d evaluations\n" % (
        rob["tuned"]["feasible"], rob["baseline"]["feasible"], rob["wall_time"], rob["evaluations"]))
