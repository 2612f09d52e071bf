// Skyhook's tuned gains (--skyhook-gains FILE): any file gives gains, or an InputError.
#include "common/input_error.h"
#include "controllers/laws/skyhook_controller.h"
#include "controllers/tuning/ga_skyhook_tuning.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string file = elevsim::fuzz::write_input(data, size, ".json");
  try {
    elevsim::load_skyhook_gains(file, elevsim::SkyhookOptions{});
  } catch (const elevsim::InputError&) {
  }
  return 0;
}
