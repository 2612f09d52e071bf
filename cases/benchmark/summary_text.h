#pragma once
// A statistic of benchmark.json as report.md and the terminal print it.

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

namespace elevsim {

// "80.1 ± 0.6" of a {mean, ci95} entry, `digits` after the point ("+80.1 ±
// 0.6" with `sign`); "—" for a null
inline std::string mean_pm(const nlohmann::json& s, int digits, bool sign = false) {
  if (s.is_null()) return "—";
  const double mean = s["mean"].get<double>();
  const double half = 0.5 * (s["ci95"][1].get<double>() - s["ci95"][0].get<double>());
  char b[64];
  std::snprintf(b, sizeof b, sign ? "%+.*f ± %.*f" : "%.*f ± %.*f", digits, mean, digits, half);
  return b;
}

}  // namespace elevsim
