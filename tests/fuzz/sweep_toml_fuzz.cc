// The sweep file (elevsim sweep FILE): any file gives the cases, or an InputError.
#include "cases/sweep/sweep_spec.h"
#include "common/input_error.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string file = elevsim::fuzz::write_input(data, size, ".toml");
  try {
    const elevsim::SweepSpec spec = elevsim::read_sweep(file);
    if (!spec.cases.empty() && spec.cases.back().parameters.size() != elevsim::sweep_parameter_columns().size())
      __builtin_trap();  // every case has a value for each parameter column
  } catch (const elevsim::InputError&) {
  }
  return 0;
}
