// The LQR weights (--weights FILE): any file gives weights, or an InputError.
#include "common/input_error.h"
#include "controllers/tuning/ga_lqr_tuning.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string file = elevsim::fuzz::write_input(data, size, ".json");
  try {
    elevsim::load_lqr_weights(file);
  } catch (const elevsim::InputError&) {
  }
  return 0;
}
