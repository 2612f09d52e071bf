#pragma once
// Equal effort (elevsim benchmark --effort-sweep N --matched-force F). A law's
// ranking at its default force says little when one law spends twice the
// force of another: each law with an effort knob (ControllerEntry::effort_knob:
// LQR's control weight, IM-SMC's force weight mu, skyhook's gains) also runs
// with the knob scaled by k over N values spaced geometrically from
// kEffortScaleMin to kEffortScaleMax, as rows NAME@effort=K beside the law
// itself (k = 1). Per load and law, the curve of the acceleration RMS
// reduction against the RMS force per shoe and against the mean actuator
// power, over the seeds; and the law's reduction at a matched RMS force per
// shoe F, interpolated seed by seed on that seed's curve, with its Student-t
// interval over the seeds and its paired difference against the reference.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cases/benchmark/benchmark_report.h"
#include "cases/benchmark/benchmark_rows.h"

namespace elevsim {

inline constexpr double kEffortScaleMin = 0.125, kEffortScaleMax = 8;
inline constexpr int kMaxEffortScales = 15;
inline constexpr double kDefaultMatchedForce_n = 40;  // N RMS per shoe

// n >= 2 scales k from kEffortScaleMin to kEffortScaleMax, geometric, each
// rounded to the three significant digits its row's name shows
std::vector<double> effort_scales(int n);
// the rows a sweep adds, law by law in the order of `names`: each law with an
// effort knob that is neither the baseline nor an ablation, at every scale but 1
std::vector<std::string> effort_rows(const std::vector<std::string>& names, const std::vector<double>& scales);
// the laws of `names` the sweep draws curves of (those effort_rows scales)
std::vector<std::string> effort_laws(const std::vector<std::string>& names);

// a curve's value at x = `at`: the points (x, y) in their order (the law's
// scales ascending), linear between the two ends of the first segment whose
// x's bracket `at` (a point at exactly `at` gives its y); nullopt when no
// segment does (`at` beyond the curve's force range)
std::optional<double> value_at(const std::vector<std::pair<double, double>>& points, double at);
// the segment value_at reads on: (i, i + 1), or (i, i) for a point at exactly `at`
std::optional<std::pair<size_t, size_t>> bracket_of(const std::vector<std::pair<double, double>>& points, double at);
// a matched value read across reductions this far apart (points) is flagged in the report
inline constexpr double kCoarseBracket_points = 10;

// benchmark.json "effort": the scales, the matched force, each law's knob;
// per load and law its curve (one point per scale: force, power and reduction
// over the seeds) and its reduction at the matched force
nlohmann::json effort_json(const BenchmarkResults& r);
extern const char* const kEffortUnits;

}  // namespace elevsim
