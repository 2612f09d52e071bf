// The car model (--mjcf FILE): any file is compiled by MuJoCo and validated
// against the structure of models/car.xml, or gives an InputError.
#include <mujoco/mujoco.h>

#include "common/input_error.h"
#include "plugin/engine_model.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = [] {
    mju_user_warning = [](const char*) {};  // warnings of odd models are not findings
    return true;
  }();
  (void)quiet;
  const std::string file = elevsim::fuzz::write_input(data, size, ".xml");
  try {
    elevsim::EngineModel::load(file);
  } catch (const elevsim::InputError&) {
  }
  return 0;
}
