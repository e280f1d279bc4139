"""pytest suite of the Python module (ctest python_pytest; PYTHONPATH=<build>/python).

Numbers are checked against independent expectations: the paper step's y(10) of the C++ API
(1.999505304), the command-line program's own outputs for the same problem (second method),
the true plant behind a noise-free log (identification), and invariants (dict == file,
keyword override == --set)."""
import json
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time

import numpy as np
import pandas as pd
import pytest

import gts

CLI = os.environ.get("GTS_CLI", "")
PAPER = "embedded:paper_fl_step_rho20"
PAPER_DICT = {
    "name": "paper_step_dict",
    "plant": {"J_m": 0.01, "J_l": 0.5, "c_m": 0.1, "c_l": 0.12, "N0": 5, "k_l": 0.2, "k_r": 0.3,
              "alpha_l": 0.002, "alpha_r": 0.001},
    "initial_state": {"theta_l": 2.0, "omega_l": 0.5, "theta_m": 10.0, "omega_m": 1.0},
    "reference": {"type": "step", "value": 2.0},
    "controller": {"type": "fl", "rho": 20, "poles": [-3, -3, -3, -3]},
    "simulation": {"t_final": 10, "rtol": 1e-8, "atol": 1e-10, "output_dt": 0.001},
}


def cli(*args):
    if not CLI:
        pytest.skip("GTS_CLI not set")
    return subprocess.run([CLI, *args], capture_output=True, text=True)


def test_paper_step_matches_the_cpp_api():
    r = gts.simulate(PAPER)
    assert r.status == "ok"
    assert abs(r.theta_l[-1] - 1.999505304) < 1e-8
    assert isinstance(r.t, np.ndarray) and r.t.shape == r.tau.shape == (10001,)
    assert r.metrics["integrator"]["steps_accepted"] == 183


def test_simulate_equals_the_command_line(tmp_path):
    r = gts.simulate(PAPER, controller__rho=2)
    out = tmp_path / "cli"
    p = cli("simulate", PAPER, "--set", "controller.rho=2", "--out", str(out), "--no-plots")
    assert p.returncode == 0, p.stderr
    m = json.loads((out / "metrics.json").read_text())
    assert r.metrics["torque_peak"] == m["torque_peak"]
    assert r.metrics["final_error"] == m["final_error"]
    traj = pd.read_csv(out / "trajectory.csv", comment="#", float_precision="round_trip")
    assert np.array_equal(traj["theta_l"].to_numpy(), r.theta_l)


def test_dict_problem_and_overrides_are_the_file_and_set():
    a = gts.simulate(PAPER)
    b = gts.simulate(PAPER_DICT)
    assert np.array_equal(a.theta_l, b.theta_l) and np.array_equal(a.tau, b.tau)
    c = gts.simulate(PAPER, controller__rho=2)
    d = gts.simulate(PAPER, sets=["controller.rho=2"])
    assert np.array_equal(c.tau, d.tau)
    assert c.metrics["torque_peak"] != a.metrics["torque_peak"]  # the override took effect


def test_bad_input_is_an_input_error_with_the_cli_message():
    with pytest.raises(gts.InputError) as e:
        gts.simulate(PAPER, controller__rhoo=2)
    assert "rhoo" in str(e.value)
    assert isinstance(e.value, ValueError)
    with pytest.raises(gts.InputError, match="J_m"):
        gts.simulate(dict(PAPER_DICT, plant=dict(PAPER_DICT["plant"], J_m=-1)))


def _paper_log(rho=20.0):
    """A noise-free 20 s log of the paper plant under PD tracking a sine (identify's default
    experiment, sampled at 1 kHz): t, tau, theta_m, theta_l."""
    r = gts.simulate("embedded:identify_paper_pd_sine")
    return pd.DataFrame({"t": r.t, "tau": r.tau, "theta_m": r.theta_m, "theta_l": r.theta_l})


def test_identify_from_a_dataframe_recovers_the_true_gap():
    df = _paper_log()
    plant = dict(PAPER_DICT["plant"])
    free = {"k_l": {"initial": 0.4}, "k_r": {"initial": 0.15}, "alpha_l": {"initial": 0.001},
            "alpha_r": {"initial": 0.002}}
    fit = gts.identify(df, plant=plant, free=free)
    assert fit.status == "ok", fit.report.get("message")
    for name in ("k_l", "k_r", "alpha_l", "alpha_r"):
        assert fit.estimates[name]["value"] == pytest.approx(plant[name], rel=1e-3)
    # The same log as a dict of arrays and as a CSV file: the same estimates.
    fit_dict = gts.identify({c: df[c].to_numpy() for c in df.columns}, plant=plant, free=free)
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "log.csv")
        df.to_csv(path, index=False)
        fit_csv = gts.identify(path, plant=plant, free=free)
    for name in free:
        v = fit.estimates[name]["value"]
        assert fit_dict.estimates[name]["value"] == v
        assert fit_csv.estimates[name]["value"] == pytest.approx(v, rel=1e-12)


def test_identify_names_a_missing_column():
    df = _paper_log().drop(columns=["tau"])
    with pytest.raises(gts.InputError, match="tau"):
        gts.identify(df, plant=PAPER_DICT["plant"], free=["k_l"])


def test_tune_equals_the_command_line(tmp_path):
    sets = ["solver.global_max_evals=60", "solver.local_max_evals=60"]
    t = gts.tune("embedded:tune_paper", sets=sets)
    assert t.status in ("ok", "not_converged", "infeasible")
    assert "controller:" in t.design_yaml
    out = tmp_path / "tune"
    args = ["tune", "embedded:tune_paper", "--out", str(out), "--no-plots"]
    for s in sets:
        args += ["--set", s]
    p = cli(*args)
    assert p.returncode in (0, 3), p.stderr
    rep = json.loads((out / "report.json").read_text())
    assert t.report["objective"] == rep["objective"]
    assert t.report["design"]["rho"] == rep["design"]["rho"]


def test_verify_passes_on_the_paper_design():
    v = gts.verify(scenarios=24, workers=2)
    assert v.passed
    assert v.report["status"] in ("ok", "passed")
    assert "Theorem 4" in v.readme


def test_runs_release_the_gil():
    ticks = []
    th = threading.Thread(target=lambda: gts.simulate(PAPER, simulation__t_final=400))
    th.start()
    while th.is_alive():
        ticks.append(time.monotonic())
        time.sleep(0.001)
    th.join()
    assert len(ticks) > 20  # the main thread ran while the simulation did


def test_ctrl_c_raises_interrupted_with_the_partial_result():
    # A run long enough to be interrupted: explicit DOPRI5 only (the default method, auto,
    # takes 1e6 s at rest in large RODAS4 steps and ends before the signal).
    code = (
        "import gts, sys\n"
        "try:\n"
        "    gts.simulate('" + PAPER + "', simulation__t_final=1e6, simulation__output_dt=1,\n"
        "                 simulation__method='dopri5')\n"
        "except gts.Interrupted as e:\n"
        "    print(e.result.status, len(e.result.t)); sys.exit(0)\n"
        "sys.exit(1)\n")
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True,
                         env=dict(os.environ))
    time.sleep(1.5)
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=30)
    assert p.returncode == 0, out
    status, n = out.split()
    assert status == "interrupted" and int(n) > 1
