// libFuzzer harness of the simulate problem parser, gts::load_problem_text (io/problem.hpp):
// the input is a problem file's text ("#@set k=v" lines are --set overrides). InputError is
// the expected outcome for bad input; anything else aborts (fuzz_common.hpp).
#include "fuzz_common.hpp"
#include "io/problem.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = gts_fuzz::to_text(data, size);
  return gts_fuzz::guarded([&] {
    gts::load_problem_text(text, "fuzz.yaml", gts_fuzz::set_lines(text), gts_fuzz::kBaseDir);
  });
}
