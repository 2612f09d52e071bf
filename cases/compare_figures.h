#pragma once
// elevsim compare's figures, drawn with gnuplot into the output folder.

#include <string>
#include <vector>

#include "analysis/atomic_output.h"
#include "analysis/vibration_metrics.h"
#include "cases/compare_study.h"

namespace elevsim {

// LOAD_INDICATOR.png for each indicator but the floor's: every case's time
// trace over the steady window (from mo.warmup_s) and its Welch PSD;
// `conditions` closes the title (sensors, commissioning, basis, rail, seed).
// False without gnuplot (at the first figure, none drawn).
bool plot_indicators(const std::string& load, const std::vector<ComparedCase>& cases, const MetricsOptions& mo,
                     const std::string& conditions, OutputFolder& out);

}  // namespace elevsim
