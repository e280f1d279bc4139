// libFuzzer harness of the tune problem parser, gts::load_tune_problem_text
// (io/tune_problem_file.hpp): the input is a tuning problem's text ("#@set k=v" lines are
// --set overrides). InputError is expected for bad input; anything else aborts.
#include "fuzz_common.hpp"
#include "io/tune_problem_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = gts_fuzz::to_text(data, size);
  return gts_fuzz::guarded(
      [&] { gts::load_tune_problem_text(text, "fuzz.yaml", gts_fuzz::set_lines(text)); });
}
