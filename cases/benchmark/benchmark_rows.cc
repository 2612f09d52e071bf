#include "cases/benchmark/benchmark_rows.h"

#include <cstdlib>

#include "common/number_text.h"

namespace elevsim {

std::string registry_name(const std::string& row) { return row.substr(0, row.find('@')); }

bool is_nominal_design(const std::string& row) {
  const std::string tail = kNominalDesignSuffix;
  return row.size() > tail.size() && row.compare(row.size() - tail.size(), tail.size(), tail) == 0;
}

std::string effort_row(const std::string& name, double scale) { return name + kEffortInfix + number_text(scale, 3); }

bool is_effort_row(const std::string& row) { return row.find(kEffortInfix) != std::string::npos; }

double effort_scale_of(const std::string& row) {
  const auto at = row.find(kEffortInfix);
  return at == std::string::npos ? 1.0 : std::strtod(row.c_str() + at + std::string(kEffortInfix).size(), nullptr);
}

}  // namespace elevsim
