#include "apps/flag_checks.h"

#include <cmath>
#include <functional>

#include "common/range_text.h"

namespace elevsim {

namespace {

// parses the whole text as a number; empty string when it is none
std::string parse(const std::string& in, double& v) {
  try {
    size_t end = 0;
    v = std::stod(in, &end);
    if (end == in.size()) return {};
  } catch (const std::exception&) {
  }
  return "'" + in + "' is not a number";
}

}  // namespace

CLI::Validator allowed_values(std::function<bool(double)> allowed, const std::string& range) {
  return CLI::Validator(
      [allowed, range](std::string& in) -> std::string {
        double v = 0;
        if (std::string e = parse(in, v); !e.empty()) return e + ": must be " + range;
        if (!std::isfinite(v) || !allowed(v)) return in + " is not allowed: must be " + range;
        return {};
      },
      range);
}

CLI::Validator positive(const std::string& unit) {
  return allowed_values([](double v) { return v > 0; }, range_text(0, INFINITY, true, unit));
}

CLI::Validator non_negative(const std::string& unit) {
  return allowed_values([](double v) { return v >= 0; }, range_text(0, INFINITY, false, unit));
}

CLI::Validator within(double lo, double hi, const std::string& unit) {
  return allowed_values([lo, hi](double v) { return v >= lo && v <= hi; }, range_text(lo, hi, false, unit));
}

CLI::Validator whole_within(long lo, long hi, const std::string& unit) {
  return allowed_values(
      [lo, hi](double v) { return v == std::floor(v) && v >= lo && v <= hi; },
      "a whole number in " + std::to_string(lo) + ".." + std::to_string(hi) + (unit.empty() ? "" : " (" + unit + ")"));
}

CLI::Validator seed_value() {
  return CLI::Validator(
      [](std::string& in) -> std::string {
        const std::string max = "18446744073709551615";  // 2^64 - 1
        const bool digits = !in.empty() && in.find_first_not_of("0123456789") == std::string::npos;
        std::string v = in;
        v.erase(0, std::min(v.find_first_not_of('0'), v.size() - 1));  // leading zeros
        if (!digits || v.size() > max.size() || (v.size() == max.size() && v > max))
          return "'" + in + "' is not allowed: must be a whole number in 0.." + max;
        return {};
      },
      "a whole number in 0..2^64-1");
}

}  // namespace elevsim
