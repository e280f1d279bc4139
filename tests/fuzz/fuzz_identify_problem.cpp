// libFuzzer harness of the identify problem parser: gts::load_yaml_with_overrides then
// gts::parse_identify_problem (io/identify_problem.hpp), log names resolved against /tmp
// (never read here). InputError is expected for bad input; anything else aborts.
#include "fuzz_common.hpp"
#include "io/identify_problem.hpp"
#include "io/problem.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = gts_fuzz::to_text(data, size);
  return gts_fuzz::guarded([&] {
    const gts::YNode root =
        gts::load_yaml_with_overrides(text, "fuzz.yaml", gts_fuzz::set_lines(text));
    gts::parse_identify_problem(root, "fuzz", gts_fuzz::kBaseDir);
  });
}
