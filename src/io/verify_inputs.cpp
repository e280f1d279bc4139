#include "io/verify_inputs.hpp"

#include "io/design_file.hpp"
#include "io/problem.hpp"
#include "model/errors.hpp"

namespace gts {

LoadedVerifyInputs load_verify_inputs(const std::string& problem,
                                      const std::vector<std::string>& sets,
                                      const std::string& design) {
  const ProblemFile pf = load_problem(problem, sets);
  LoadedVerifyInputs l;
  l.problem_name = pf.name;
  l.problem_source = pf.source;
  VerifyInputs& in = l.inputs;
  in.plant = pf.sim.plant;
  in.design = pf.sim.controller;
  in.x0 = pf.sim.x0;
  in.reference = pf.sim.reference;
  in.t_final = pf.sim.t_final;
  if (!design.empty()) {
    const DesignFile d = load_design(design);
    l.design_source = design;
    if (d.plant) in.plant = *d.plant;
    in.design = d.controller;
    if (d.x0) in.x0 = *d.x0;
    if (d.reference) in.reference = *d.reference;
    if (d.t_final) in.t_final = *d.t_final;
  }
  const std::string where =
      design.empty() ? pf.source + ": controller.type" : design + ": controller.type";
  if (in.design.type != ControllerType::fl)
    throw InputError(where + " = " + to_string(in.design.type) +
                     ": gts verify checks the feedback-linearising law of Theorem 4; use type fl "
                     "(the derived law; the printed (17) is compared inside the report)");
  return l;
}

}  // namespace gts
