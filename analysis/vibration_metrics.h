#pragma once
// metrics.json of a run: the paper's indicators of the car at its centre of
// mass over the steady window (a documented warm-up discarded).

#include <nlohmann/json.hpp>

#include "analysis/csv_table.h"
#include "analysis/indicators.h"

namespace elevsim {

// the start of a record left out of the indicators, by default (s): the car's
// modes (zeta ~ 1 %) take about 10 s to reach their steady state; every
// command's and a sweep's --warmup default
inline constexpr double kDefaultWarmup_s = 10;

struct MetricsOptions {
  double warmup_s = kDefaultWarmup_s;  // discarded start (s)
  WelchOptions welch;
};

// which time-series column each indicator of metrics.json is computed from
struct MetricSource {
  const char* key;     // JSON key
  const char* column;  // time-series column
  const char* unit;    // unit of max and rms (fp is unit^2/Hz)
};
const std::vector<MetricSource>& metric_sources();

// window [t0, t1] and the indicators; the table needs columns t and those of metric_sources()
nlohmann::json vibration_metrics(const Table& ts, const MetricsOptions& opt = {});

// the actuators over the same window: {"force": {"max", "rms"}} (N, over the
// four actuators) and "power_w", the mean of the power column (W)
nlohmann::json actuator_metrics(const Table& ts, double warmup_s);

}  // namespace elevsim
