#pragma once
// A change of load during every run (elevsim benchmark --load-change T): from
// T on, the light car carries the rated load (the heavy car's mass and tilt
// inertia), or the heavy car loses it, while every law keeps the design it was
// prepared with. Per case, of the centre-of-mass acceleration after T:
//   - the RMS over [T, end], over the first kJustAfter_s after T, and over the
//     last third of [T, end] (the steady state after the change);
//   - the RMS over windows of kChangeWindow_s starting every kChangeStep_s
//     from T on.
// Against the passive car on the same seed (which meets the same change):
// the reductions over those three spans. Against the same law with the same
// design run on the changed car from the start, on the same seed (the
// reference: after the change's transient dies out the two runs coincide, so
// their ratio is free of the rail's luck): the recovery time, the start of the
// first window after T from which every window's RMS is within
// kRecoveryTolerance of the reference's, and the excess of the first
// kJustAfter_s's RMS over the reference's. A law the change does not disturb
// recovers at 0.

#include <nlohmann/json.hpp>
#include <vector>

#include "analysis/csv_table.h"
#include "cases/benchmark/benchmark_report.h"

namespace elevsim {

inline constexpr double kChangeWindow_s = 1.0, kChangeStep_s = 0.1, kJustAfter_s = 2.0;
inline constexpr double kRecoveryTolerance = 0.10;

// the RMS of a record's centre-of-mass acceleration (column a_com) over its
// samples with from_s <= t < to_s (m/s^2; 0 when there are none)
double acceleration_rms(const Table& ts, double from_s, double to_s);

// the change's record of one run (table columns t and a_com): the windows
// kChangeStep_s apart, the first at T, the last ending by the record's end
ChangeRecord change_record(const Table& ts, double change_s);

// the recovery time (s) of a run's windows against its reference's, by the
// rule above; the windows of both in the same order and number
double recovery_time_s(const std::vector<double>& run, const std::vector<double>& reference);

// a case's "load_change": its reductions after T against the passive case on
// the same load and seed, its recovery time and first seconds' excess against
// its reference; both runs stable
nlohmann::json load_change_result(const ChangeRecord& law, const ChangeRecord& passive);

// benchmark.json "load_change_summary": LOAD: LAW: each of the case's
// load_change values, {mean, ci95, n} over the seeds
nlohmann::json load_change_summary(const BenchmarkResults& r);
extern const char* const kLoadChangeUnits;

}  // namespace elevsim
