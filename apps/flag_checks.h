#pragma once
// Checks of numeric flags whose failure reads as one line naming the allowed
// range in its unit ("--mass: -5 is not allowed: must be positive (kg)"),
// instead of CLI11's bounds written out in full. NaN and infinities are refused.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace elevsim {

// unit: SI unit of the flag, as printed ("kg", "s", "Hz"); empty for a pure number
CLI::Validator positive(const std::string& unit);
CLI::Validator non_negative(const std::string& unit);
// lo <= value <= hi
CLI::Validator within(double lo, double hi, const std::string& unit);
// a whole number lo..hi
CLI::Validator whole_within(long lo, long hi, const std::string& unit = "");
// a finite value that `allowed` passes; `range` says which do ("within 0..1 (s)")
CLI::Validator allowed_values(std::function<bool(double)> allowed, const std::string& range);
// a seed: the exact digits of an integer in 0..2^64-1 (never rounded or clamped)
CLI::Validator seed_value();

}  // namespace elevsim
