// libFuzzer harness of the log CSV reader, gts::parse_log (io/csv.hpp), plus the generic
// gts::parse_csv with read_all (every column numeric) on the same text. InputError is the
// expected outcome for bad input; anything else aborts (fuzz_common.hpp).
#include "fuzz_common.hpp"
#include "io/csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = gts_fuzz::to_text(data, size);
  gts_fuzz::guarded([&] { gts::parse_log(text, "fuzz.csv"); });
  return gts_fuzz::guarded([&] {
    gts::CsvReadOptions opt;
    opt.read_all = true;
    opt.increasing = "t";
    gts::parse_csv(text, "fuzz.csv", opt);
  });
}
