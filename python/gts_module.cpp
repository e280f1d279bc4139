// The Python module gts._gts (pybind11): gts's commands as functions on Python values. The
// public API (python/gts/__init__.py) turns dicts, DataFrames and keyword overrides into the
// problem text and --set strings these take, and wraps the results.
//
// Every run releases the GIL and runs on a worker thread; the calling (main) thread wakes
// every 50 ms, takes the GIL and lets Python handle pending signals (PyErr_CheckSignals):
// Ctrl-C raises the run's interrupt flag, the run stops as the CLI's does (status
// interrupted, partial results kept) and the result comes back with interrupted = True
// (the wrapper raises gts.Interrupted carrying it). An InputError becomes gts.InputError (a
// ValueError) with the CLI's message.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <map>
#include <optional>
#include <thread>

#include "analysis/simulation_run.hpp"
#include "identify/identify.hpp"
#include "io/experiment_log.hpp"
#include "io/files.hpp"
#include "io/identify_problem.hpp"
#include "io/problem.hpp"
#include "io/tune_problem_file.hpp"
#include "io/verify_inputs.hpp"
#include "model/errors.hpp"
#include "model/parallel.hpp"
#include "report/identify_report.hpp"
#include "report/simulate_report.hpp"
#include "report/tune_report.hpp"
#include "report/verify_report.hpp"
#include "tune/tune_outcome.hpp"
#include "tune/tuner.hpp"

namespace py = pybind11;

namespace {

// Runs f(flag) on a worker thread with the GIL released, polling Python's signal handlers.
template <class F>
auto run_interruptible(F&& f, bool& interrupted) {
  std::atomic<bool> flag{false}, done{false};
  using R = decltype(f(static_cast<const std::atomic<bool>*>(&flag)));
  std::optional<R> result;
  std::exception_ptr error;
  {
    py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        result.emplace(f(&flag));
      } catch (...) {
        error = std::current_exception();
      }
      done = true;
    });
    while (!done) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) {  // KeyboardInterrupt (or another handler's error)
        PyErr_Clear();
        flag = true;
        interrupted = true;
      }
    }
    worker.join();
  }
  if (error) std::rethrow_exception(error);
  return std::move(*result);
}

py::array_t<double> array(const std::vector<double>& v) {
  py::array_t<double> a(py::ssize_t(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

py::object json_to_py(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

gts::ProblemFile load_any_problem(const std::string& problem, bool is_text,
                                  const std::vector<std::string>& sets) {
  return is_text ? gts::load_problem_text(problem, "python", sets)
                 : gts::load_problem(problem, sets);
}

// gts simulate: arrays of the trajectory and metrics.json as a dict.
py::dict simulate(const std::string& problem, bool is_text, const std::vector<std::string>& sets) {
  bool interrupted = false;
  gts::ProblemFile pf;
  const gts::SimulationRun run = run_interruptible(
      [&](const std::atomic<bool>* flag) {
        pf = load_any_problem(problem, is_text, sets);
        pf.sim.integrator.interrupt = flag;
        return gts::run_simulation(pf.sim, pf.metrics);
      },
      interrupted);
  const gts::Trajectory& tr = run.result.traj;
  std::vector<double> cols[5];
  for (size_t i = 0; i < tr.t.size(); ++i) {
    for (int c = 0; c < 4; ++c) cols[c].push_back(tr.x[i][c]);
    cols[4].push_back(tr.theta(i, pf.sim.plant.N0));
  }
  py::dict d;
  d["t"] = array(tr.t);
  d["ref"] = array(tr.ref);
  d["tau"] = array(tr.tau);
  d["theta_l"] = array(cols[0]);
  d["omega_l"] = array(cols[1]);
  d["theta_m"] = array(cols[2]);
  d["omega_m"] = array(cols[3]);
  d["theta"] = array(cols[4]);
  d["status"] = gts::to_string(run.result.stats.status);
  d["metrics"] = json_to_py(gts::simulation_metrics_json(pf, run));
  d["name"] = pf.name;
  d["interrupted"] = interrupted;
  return d;
}

// One log: a CSV path, or columns t, tau, theta_m, theta_l (and omega_m, omega_l) as arrays.
struct LogInput {
  std::string name;
  std::string path;  // non-empty: read the CSV
  std::map<std::string, std::vector<double>> columns;
};

// `ro`: the problem's identify.columns (CSV paths) and identify.sensors (motor only: no
// theta_l, arrays or CSV).
gts::ExperimentLog experiment_of(const LogInput& in, bool with_omega_m, bool with_omega_l,
                                 const gts::LogReadOptions& ro) {
  if (!in.path.empty()) return gts::read_experiment_log(in.path, with_omega_m, with_omega_l, ro);
  gts::ExperimentLog e;
  e.name = in.name;
  auto column = [&](const std::string& c, bool required) -> std::vector<double> {
    auto it = in.columns.find(c);
    if (it == in.columns.end()) {
      if (required) throw gts::InputError(in.name + ": missing column " + c);
      return {};
    }
    return it->second;
  };
  e.t = column("t", true);
  e.tau = column("tau", true);
  e.theta_m = column("theta_m", true);
  if (!ro.motor_only) e.theta_l = column("theta_l", true);
  if (with_omega_m) e.omega_m = column("omega_m", true);
  if (with_omega_l) e.omega_l = column("omega_l", true);
  gts::validate_log(e);
  return e;
}

// gts identify on the problem text (its identify.logs name the logs given here).
// `plant_file`: a YAML file whose plant: block (or the whole file) is the plant, as
// gts identify --plant.
py::dict identify(const std::string& problem_text, const std::vector<std::string>& sets,
                  const std::vector<LogInput>& logs, const std::vector<LogInput>& held,
                  const std::string& plant_file) {
  bool interrupted = false;
  gts::IdentifyProblem pb;
  const gts::IdentifyResult r = run_interruptible(
      [&](const std::atomic<bool>* flag) {
        gts::YNode tree =
            gts::load_yaml_with_overrides(problem_text, "<python identify problem>", sets);
        if (!plant_file.empty()) {
          const gts::YNode pf =
              gts::load_yaml_text(gts::read_text_file(plant_file, "plant"), plant_file);
          tree.node["plant"] = pf.has("plant") ? pf.node["plant"] : pf.node;
        }
        pb = gts::parse_identify_problem(tree, "identify", ".");
        std::vector<gts::ExperimentLog> fit, validate;
        for (const LogInput& l : logs)
          fit.push_back(experiment_of(l, pb.use_omega_m, pb.use_omega_l, pb.columns));
        for (const LogInput& l : held)
          validate.push_back(experiment_of(l, false, false, pb.columns));
        gts::IdentifyOptions opt = pb.options;
        opt.interrupt = flag;
        return gts::identify(fit, opt, validate);
      },
      interrupted);
  py::dict d;
  d["report"] = json_to_py(gts::identify_report_json(pb, r, {}, nullptr));
  d["identified_yaml"] = gts::identified_yaml(pb, r);
  d["status"] = gts::to_string(r.status);
  d["interrupted"] = interrupted;
  return d;
}

// gts tune (one tune; report.json as a dict and design.yaml's text).
py::dict tune(const std::string& problem, bool is_text, const std::vector<std::string>& sets) {
  bool interrupted = false;
  gts::TuneProblem p;
  std::string source;
  const gts::TuneOutcome o = run_interruptible(
      [&](const std::atomic<bool>* flag) {
        const gts::TuneProblemFile f = is_text
                                           ? gts::load_tune_problem_text(problem, "python", sets)
                                           : gts::load_tune_problem(problem, sets);
        p = f.problem;
        source = f.source;
        gts::prepare_tune_problem(p);
        gts::SolverControl control;
        control.interrupt = flag;
        return gts::tune_outcome(p, gts::run_tune(p, control));
      },
      interrupted);
  py::dict d;
  d["report"] = json_to_py(gts::tune_report_json(p, o, source));
  d["design_yaml"] =
      gts::design_yaml(p, o.result.best.design, p.name + "_design", "gts.tune (Python) " + p.name);
  d["status"] = gts::to_string(o.result.status);
  d["interrupted"] = interrupted;
  return d;
}

// gts verify: writes the report into `out` (the wrapper reads verification.json back).
py::dict verify(const std::string& problem, const std::vector<std::string>& sets,
                const std::string& design, int scenarios, int workers, const std::string& out) {
  if (scenarios < 0)
    throw gts::InputError("scenarios " + std::to_string(scenarios) + ": must be ≥ 0");
  if (workers < 0 || workers > 1024)
    throw gts::InputError("workers " + std::to_string(workers) +
                          ": must be in [1, 1024] (0: the hardware threads)");
  if (workers == 0) workers = gts::default_workers();
  bool interrupted = false;
  gts::LoadedVerifyInputs loaded;
  const gts::VerificationReport rep = run_interruptible(
      [&](const std::atomic<bool>* flag) {
        loaded = gts::load_verify_inputs(problem, sets, design);
        gts::VerifyOptions o;
        o.max_scenarios = scenarios;
        o.workers = workers;
        o.interrupt = o.sim.interrupt = flag;
        return gts::run_verification(loaded.inputs, o);
      },
      interrupted);
  py::dict d;
  d["interrupted"] = interrupted || rep.interrupted;
  d["passed"] = rep.passed();
  if (!(interrupted || rep.interrupted)) {
    gts::VerifyReportInfo info;
    info.problem_name = loaded.problem_name;
    info.problem_source = loaded.problem_source;
    info.design_source = loaded.design_source;
    info.command = "gts.verify (Python)";
    info.plots = false;
    gts::write_verification_report(out, rep, loaded.inputs, info);
  }
  return d;
}

}  // namespace

PYBIND11_MODULE(_gts, m) {
  m.doc() = "gts: gear transmission servo systems with backlash (C++ core; see gts.__doc__)";
  py::register_exception<gts::InputError>(m, "InputError", PyExc_ValueError);
  py::class_<LogInput>(m, "LogInput")
      .def(py::init<>())
      .def_readwrite("name", &LogInput::name)
      .def_readwrite("path", &LogInput::path)
      .def_readwrite("columns", &LogInput::columns);
  m.def("simulate", &simulate, py::arg("problem"), py::arg("is_text"), py::arg("sets"));
  m.def("identify", &identify, py::arg("problem_text"), py::arg("sets"), py::arg("logs"),
        py::arg("held"), py::arg("plant_file"));
  m.def("tune", &tune, py::arg("problem"), py::arg("is_text"), py::arg("sets"));
  m.def("verify", &verify, py::arg("problem"), py::arg("sets"), py::arg("design"),
        py::arg("scenarios"), py::arg("workers"), py::arg("out"));
  m.attr("__version__") = GTS_VERSION;
}
