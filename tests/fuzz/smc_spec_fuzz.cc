// The --smc KEY=VALUE,... list: any text gives IM-SMC options or an InputError.
#include "cases/case_options.h"
#include "common/input_error.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  elevsim::ControlOptions o;
  o.law_options["smc"] = elevsim::fuzz::text(data, size);
  try {
    elevsim::controller_setup(o);
  } catch (const elevsim::InputError&) {
  }
  return 0;
}
