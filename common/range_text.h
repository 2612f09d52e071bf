#pragma once
// A range of allowed values in words, the same everywhere a flag, a field or a
// file's key is refused: "positive (Hz)", "zero or positive (s)",
// "within 0..1 (s)", "within 0..1000, above 0".

#include <cmath>
#include <string>

#include "common/number_text.h"

namespace elevsim {

// [lo, hi] (above lo when above_lo; hi infinite: no upper bound); unit as
// printed ("s", "kg m^2"), empty for a pure number
inline std::string range_text(double lo, double hi, bool above_lo, const std::string& unit) {
  const std::string in_unit = unit.empty() ? "" : " (" + unit + ")";
  if (std::isinf(hi) && lo == 0) return (above_lo ? "positive" : "zero or positive") + in_unit;
  return "within " + number_text(lo) + ".." + number_text(hi) + (above_lo ? ", above " + number_text(lo) : "") +
         in_unit;
}

}  // namespace elevsim
