// The --rail grammar: any spec gives a rail excitation that plays back, or an
// InputError. csv: terms are left to rail_csv_fuzz; wavelengths and blends
// that ask for millions of samples (allowed up to 5e7) are skipped for speed.
#include <cstdlib>

#include "common/input_error.h"
#include "plugin/rail_profile.h"
#include "tests/fuzz/fuzz_input.h"

namespace {
bool heavy(const std::string& spec) {
  for (const char* key : {"lmin=", "blend="})
    for (size_t at = spec.find(key); at != std::string::npos; at = spec.find(key, at + 1)) {
      const double v = std::strtod(spec.c_str() + at + std::char_traits<char>::length(key), nullptr);
      if (v >= 1e-7 && v < 1e-4) return true;
    }
  return false;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string spec = elevsim::fuzz::text(data, size);
  if (spec.find("csv:") != std::string::npos || heavy(spec)) return 0;
  elevsim::RailContext ctx;
  ctx.duration_s = 0.5;
  ctx.speed_mps = 1;
  try {
    const auto rail = elevsim::make_rail(spec, ctx);
    elevsim::RailSample s;
    for (double t : {0.0, 0.1234, 0.5}) rail->at(t, s);
    rail->describe();
  } catch (const elevsim::InputError&) {
  }
  return 0;
}
