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

// the indicators of metrics.json, the one list of them: which time-series
// column each is computed from and its units, as JSON names them and as CSV
// headers spell them
struct MetricSource {
  const char* key;          // JSON key
  const char* column;       // time-series column
  const char* unit;         // unit of max and rms (fp is unit^2/Hz)
  const char* csv_unit;     // the same in a CSV header ("m_s2")
  const char* csv_fp_unit;  // fp's unit in a CSV header ("m2_s4_per_hz")
  bool at_centre_of_mass;   // one of the paper's indicators of the car body (Tables 3-5)
};
const std::vector<MetricSource>& metric_sources();
// the paper's four at the centre of mass: acceleration, displacement, angle, angular acceleration
std::vector<const MetricSource*> centre_of_mass_metrics();
// {key: unit} of those four, for a results file's "units"
nlohmann::json indicator_units_json();

// window [t0, t1] and the indicators; the table needs columns t and those of metric_sources()
nlohmann::json vibration_metrics(const Table& ts, const MetricsOptions& opt = {});

// the actuators over the same window: {"force": {"max", "rms"}} (N, over the
// four actuators) and "power_w", the mean of the power column (W)
nlohmann::json actuator_metrics(const Table& ts, double warmup_s);

}  // namespace elevsim
