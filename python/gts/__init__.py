"""gts: gear transmission servo systems with backlash, from Python.

The C++ toolkit's commands as functions (the same parsers, checks and messages as the ``gts``
command line; README.md of the repository):

    import gts
    r = gts.simulate("embedded:paper_fl_step_rho20")             # a problem file, or a dict
    r = gts.simulate(problem_dict, controller__rho=2)             # overrides: key__path=value
    r.t, r.theta_l, r.tau, r.metrics["torque_peak"]               # NumPy arrays, a dict
    fit = gts.identify(df, plant=plant_dict, free=["k_l", "k_r", "alpha_l", "alpha_r"])
    fit.estimates["k_l"]["value"], fit.identified_yaml
    t = gts.tune("embedded:tune_paper", solver__local_max_evals=200)
    t.report["objective"], t.design_yaml
    v = gts.verify()                                              # the paper's claims

Problems are YAML files (``embedded:NAME`` for the built-in ones) or dicts with the same keys.
Keyword overrides name a key path with ``__`` for ``.`` (``controller__rho=2`` is
``--set controller.rho=2``); ``sets=["controller.rho=2"]`` takes them as the CLI writes them.

Bad input raises :class:`InputError` (a ``ValueError``) with the CLI's message. A run that
does not succeed returns a result whose ``status`` says why (the CLI's exit code 3). Ctrl-C
stops a run like the CLI does and raises :class:`Interrupted` (a ``KeyboardInterrupt``) whose
``result`` holds what was computed so far. Runs release the GIL.
"""
import json
import os
import tempfile

from . import _gts

__version__ = _gts.__version__
InputError = _gts.InputError


class Interrupted(KeyboardInterrupt):
    """Ctrl-C during a run; ``result`` holds the partial result (status interrupted)."""

    def __init__(self, result):
        super().__init__("gts: interrupted; the partial result is in .result")
        self.result = result


class Result:
    """A run's result: its fields as attributes (``keys()`` lists them)."""

    def __init__(self, fields):
        self.__dict__.update(fields)

    def keys(self):
        return list(self.__dict__)

    def __repr__(self):
        status = self.__dict__.get("status", "?")
        return f"<gts result status={status}: {', '.join(self.keys())}>"


def _sets(sets, overrides):
    out = list(sets or [])
    for k, v in overrides.items():
        out.append(k.replace("__", ".") + "=" + json.dumps(v))
    return out


def _problem(problem):
    """(text or path, is_text) of a path, "embedded:NAME" or dict."""
    if isinstance(problem, dict):
        return json.dumps(problem), True
    if isinstance(problem, (str, os.PathLike)):
        return os.fspath(problem), False
    raise InputError(f"problem: expected a file name, embedded:NAME or a dict, got {type(problem).__name__}")


def _finish(fields):
    r = Result(fields)
    if fields.get("interrupted"):
        raise Interrupted(r)
    return r


def simulate(problem, sets=None, **overrides):
    """Simulates one closed loop (``gts simulate``). Returns t, ref, tau, theta_l, omega_l,
    theta_m, omega_m, theta (NumPy arrays on the output grid), metrics (metrics.json as a
    dict), status and name."""
    text, is_text = _problem(problem)
    return _finish(_gts.simulate(text, is_text, _sets(sets, overrides)))


_LOG_COLUMNS = ("t", "tau", "theta_m", "theta_l", "omega_m", "omega_l")


def _log_input(data, name):
    li = _gts.LogInput()
    li.name = name
    if isinstance(data, (str, os.PathLike)):
        li.path = os.fspath(data)
        li.name = li.path
        return li
    columns = {}
    if hasattr(data, "columns") and hasattr(data, "to_numpy"):  # a pandas DataFrame
        for c in _LOG_COLUMNS:
            if c in data.columns:
                columns[c] = [float(x) for x in data[c].to_numpy(dtype=float)]
    elif isinstance(data, dict):
        for c in _LOG_COLUMNS:
            if c in data:
                columns[c] = [float(x) for x in data[c]]
    else:
        raise InputError(f"{name}: expected a CSV file name, a pandas DataFrame or a dict of "
                         f"arrays with columns {', '.join(_LOG_COLUMNS[:4])}")
    li.columns = columns
    return li


def identify(logs, plant, free, validate=None, sets=None, **options):
    """Identifies plant parameters from logs (``gts identify``).

    logs: one log or a list; each a CSV file name, a pandas DataFrame or a dict of arrays with
    columns t [s], tau [N·m], theta_m, theta_l [rad] (omega_m, omega_l [rad/s] with
    use_speeds). plant: the nine parameters (a dict, or a YAML file with a plant: block) — the
    fixed values and the guesses of the free ones. free: names, or a dict name -> settings
    ({"initial": 0.4, "lower": ..., "upper": ...}). options: further identify: keys
    (input_hold="zoh", model="hard_events", ...). Returns report (report.json as a dict),
    estimates (name -> value, std, ci95, ...), identified_yaml and status."""
    if not isinstance(logs, (list, tuple)):
        logs = [logs]
    held = list(validate or [])
    plant_file = ""
    if isinstance(plant, (str, os.PathLike)):  # read by the C++ side, as gts identify --plant
        plant_file, plant = os.fspath(plant), {}
    fit_inputs = [_log_input(d, f"<python log {i + 1}>") for i, d in enumerate(logs)]
    held_inputs = [_log_input(d, f"<python validate {i + 1}>") for i, d in enumerate(held)]
    ident = {"logs": [li.name for li in fit_inputs], "free": free if isinstance(free, dict)
             else {n: {} for n in free}}
    if held_inputs:
        ident["validate"] = [li.name for li in held_inputs]
    ident.update(options)
    problem = {"name": "identify", "plant": plant, "identify": ident}
    r = _finish(_gts.identify(json.dumps(problem), list(sets or []), fit_inputs, held_inputs,
                              plant_file))
    r.estimates = r.report.get("estimates", {})
    return r


def tune(problem, sets=None, **overrides):
    """Tunes poles and soft degree for a spec (``gts tune``, one run; the Pareto sweep is the
    CLI's --pareto). Returns report (report.json as a dict), design_yaml (a gts simulate
    problem with the tuned controller) and status."""
    text, is_text = _problem(problem)
    return _finish(_gts.tune(text, is_text, _sets(sets, overrides)))


def verify(problem="embedded:paper_fl_step_rho20", design=None, scenarios=0, workers=0,
           sets=None, **overrides):
    """Checks the paper's claims and a design against the Theorem-4 bounds (``gts verify``).
    design: a design.yaml of gts tune (or any problem whose controller is the design).
    workers: threads (0: the hardware threads, as gts verify's default; results do not depend
    on it).
    Returns report (verification.json as a dict), passed and readme (README.md's text)."""
    text, is_text = _problem(problem)
    if is_text:
        raise InputError("verify: problem: give a file name or embedded:NAME")
    with tempfile.TemporaryDirectory(prefix="gts-verify-") as out:
        r = _gts.verify(text, _sets(sets, overrides), os.fspath(design or ""), int(scenarios),
                        int(workers), out)
        if not r["interrupted"]:
            with open(os.path.join(out, "verification.json"), encoding="utf-8") as f:
                r["report"] = json.load(f)
            with open(os.path.join(out, "README.md"), encoding="utf-8") as f:
                r["readme"] = f.read()
    return _finish(r)
