#include <cmath>
#include <sstream>

#include "analysis/claims.hpp"

namespace gts {

std::string fmt(double v, int sig) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream os;
  os.precision(sig);
  os << v;
  return os.str();
}

}  // namespace gts
