#pragma once
// How the case pipeline reports its long stages (GA tuning, the identification
// experiment, a simulation) without printing: the caller opens one report per
// stage, by its label, and is told the fraction done (0..1).

#include <functional>
#include <string>

namespace elevsim {

using ProgressReport = std::function<void(double fraction)>;
using ProgressReports = std::function<ProgressReport(const std::string& label)>;

// the report of one stage; one that does nothing when `reports` is empty
inline ProgressReport open_progress(const ProgressReports& reports, const std::string& label) {
  if (!reports) return [](double) {};
  return reports(label);
}

}  // namespace elevsim
