// IM-SMC's tuned parameters (--smc-parameters FILE): any file gives parameters, or an InputError.
#include "common/input_error.h"
#include "controllers/laws/im_smc_controller.h"
#include "controllers/tuning/ga_smc_tuning.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string file = elevsim::fuzz::write_input(data, size, ".json");
  try {
    elevsim::load_smc_parameters(file, elevsim::ImSmcOptions{});
  } catch (const elevsim::InputError&) {
  }
  return 0;
}
