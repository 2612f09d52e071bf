// The measured rail profile (--rail csv:FILE): any file gives a profile that
// plays back, or an InputError.
#include "common/input_error.h"
#include "plugin/rail_profile.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string file = elevsim::fuzz::write_input(data, size, ".csv");
  elevsim::RailContext ctx;
  ctx.duration_s = 0.5;
  ctx.speed_mps = 1;
  try {
    const auto rail = elevsim::make_rail("csv:" + file, ctx);
    elevsim::RailSample s;
    for (double t : {0.0, 0.1234, 0.5, 1.0}) rail->at(t, s);
  } catch (const elevsim::InputError&) {
  }
  return 0;
}
