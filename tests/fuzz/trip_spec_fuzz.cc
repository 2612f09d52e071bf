// The --trip KEY=VALUE,... list: any text gives a trip whose profile stays in
// the shaft with finite, limited speed and acceleration, or an InputError.
#include <cmath>
#include <cstdlib>

#include "common/input_error.h"
#include "plugin/shaft_rails.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const elevsim::TripSpec s = elevsim::parse_trip_flag(elevsim::fuzz::text(data, size));
    const elevsim::TripProfile p(s);
    const double T = p.duration_s();
    if (!std::isfinite(T) || !(T >= 0)) std::abort();
    for (double f : {0.0, 0.1, 0.37, 0.5, 0.81, 1.0}) {
      const elevsim::TripState st = p.at(f * T);
      const double slack = 1e-9 * (1 + s.height_m);
      if (!(st.z >= -slack && st.z <= s.height_m + slack)) std::abort();
      if (!(std::abs(st.v) <= s.speed_mps * (1 + 1e-9))) std::abort();
      if (!(std::abs(st.a) <= s.acceleration_mps2 * (1 + 1e-9))) std::abort();
    }
  } catch (const elevsim::InputError&) {
  }
  return 0;
}
