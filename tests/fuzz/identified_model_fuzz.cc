// The identified model (--identified FILE): any file gives a state-space model
// of consistent sizes, or an InputError; with and without --adapt on.
#include "cases/controller_files.h"
#include "common/input_error.h"
#include "controllers/laws/im_smc_controller.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string file = elevsim::fuzz::write_input(data, size, ".json");
  for (bool adapt : {false, true}) {
    elevsim::ControllerSetup setup;
    setup.hand.at<elevsim::ImSmcOptions>().adapt = adapt;
    try {
      elevsim::load_identified_model(file, setup);
    } catch (const elevsim::InputError&) {
    }
  }
  return 0;
}
