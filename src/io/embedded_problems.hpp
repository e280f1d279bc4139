#pragma once
// The problems/*.yaml files compiled into the binary (defaults of `gts reproduce` etc.).
#include <string>
#include <vector>

namespace gts {
struct EmbeddedProblem {
  std::string name;  // file name without .yaml
  std::string yaml;  // its text
};
const std::vector<EmbeddedProblem>& embedded_problems();
// The text of problems/<name>.yaml; throws InputError listing the names when unknown.
const std::string& embedded_problem(const std::string& name);
}  // namespace gts
