#include "io/embedded_problems.hpp"
#include "model/errors.hpp"

namespace gts {
const std::string& embedded_problem(const std::string& name) {
  for (const auto& p : embedded_problems())
    if (p.name == name) return p.yaml;
  std::string names;
  for (const auto& p : embedded_problems()) names += (names.empty() ? "" : ", ") + p.name;
  throw InputError("no embedded problem '" + name + "' (have: " + names + ")");
}
}  // namespace gts
