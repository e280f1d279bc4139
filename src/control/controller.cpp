#include "control/controller.hpp"

namespace gts {
const char* to_string(ControllerType t) {
  switch (t) {
    case ControllerType::fl:
      return "fl";
    case ControllerType::fl_printed:
      return "fl_printed";
    case ControllerType::pd:
      return "pd";
    case ControllerType::pd_observer:
      return "pd_observer";
    case ControllerType::open_loop:
      return "open_loop";
  }
  return "?";
}
}  // namespace gts
