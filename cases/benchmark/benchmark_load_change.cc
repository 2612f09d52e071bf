#include "cases/benchmark/benchmark_load_change.h"

#include <cmath>
#include <stdexcept>

#include "analysis/seed_statistics.h"

namespace elevsim {

const char* const kLoadChangeUnits =
    "LOAD: CONTROLLER: over the seeds, {mean, ci95 (Student's t), n}: reduction_after_percent (%, the "
    "centre-of-mass acceleration RMS over [T, end] against the passive car's on the same seed, which meets the "
    "same change), reduction_first_2s_percent (over [T, T + 2 s]), reduction_steady_percent (over the last third "
    "of [T, end]); against the same law and design run on the changed car from the start on the same seed (the "
    "reference): first_2s_excess_percent (%, the RMS over [T, T + 2 s] over the reference's, minus 1) and "
    "recovery_time_s (s after T: the start of the first 1 s window, windows every 0.1 s, from which every window's "
    "RMS is within 10 % of the reference's); a case's after_rms_m_s2 and first_2s_rms_m_s2: its own RMS over "
    "[T, end] and [T, T + 2 s] (m/s^2)";

double acceleration_rms(const Table& ts, double from_s, double to_s) {
  const std::vector<double>& t = ts.column("t");
  const std::vector<double>& a = ts.column("a_com");
  double ss = 0;
  long n = 0;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] >= from_s - 1e-9 && t[i] < to_s - 1e-9) ss += a[i] * a[i], ++n;
  return n > 0 ? std::sqrt(ss / n) : 0.0;
}

ChangeRecord change_record(const Table& ts, double change_s) {
  const std::vector<double>& t = ts.column("t");
  ChangeRecord r;
  if (t.empty()) return r;
  const double end = t.back(), steady_from = change_s + 2.0 / 3.0 * (end - change_s);
  r.after_rms = acceleration_rms(ts, change_s, end + 1);
  r.just_after_rms = acceleration_rms(ts, change_s, change_s + kJustAfter_s);
  r.steady_rms = acceleration_rms(ts, steady_from, end + 1);
  for (int k = 0;; ++k) {
    const double from = change_s + k * kChangeStep_s;
    if (from + kChangeWindow_s > end + 1e-9) break;
    r.window_rms.push_back(acceleration_rms(ts, from, from + kChangeWindow_s));
  }
  return r;
}

double recovery_time_s(const std::vector<double>& run, const std::vector<double>& reference) {
  if (run.size() != reference.size()) throw std::invalid_argument("recovery_time_s: windows of different runs");
  size_t first = run.size();  // the first window of the last stretch of windows within the tolerance
  for (size_t k = run.size(); k-- > 0;) {
    if (!(std::abs(run[k] - reference[k]) <= kRecoveryTolerance * reference[k])) break;
    first = k;
  }
  return static_cast<double>(first) * kChangeStep_s;
}

nlohmann::json load_change_result(const ChangeRecord& law, const ChangeRecord& passive) {
  auto reduction = [](double v, double p) { return p > 0 ? 100.0 * (1 - v / p) : 0.0; };
  const double ref = law.reference_just_after_rms;
  return {{"reduction_after_percent", reduction(law.after_rms, passive.after_rms)},
          {"reduction_first_2s_percent", reduction(law.just_after_rms, passive.just_after_rms)},
          {"reduction_steady_percent", reduction(law.steady_rms, passive.steady_rms)},
          {"first_2s_excess_percent", ref > 0 ? 100.0 * (law.just_after_rms / ref - 1) : 0.0},
          {"recovery_time_s", recovery_time_s(law.window_rms, law.reference_window_rms)},
          {"after_rms_m_s2", law.after_rms},
          {"first_2s_rms_m_s2", law.just_after_rms}};
}

nlohmann::json load_change_summary(const BenchmarkResults& r) {
  nlohmann::json j = nlohmann::json::object();
  const char* const keys[] = {"reduction_after_percent", "reduction_first_2s_percent", "reduction_steady_percent",
                              "first_2s_excess_percent", "recovery_time_s"};
  for (const auto& load : r.loads)
    for (const auto& name : r.controllers) {
      if (name == r.baseline) continue;
      for (const char* key : keys) {
        std::vector<double> v;
        for (const auto& c : r.cases)
          if (c.load == load && c.controller == name && c.draw == 0 && c.load_change.contains(key))
            v.push_back(c.load_change[key].get<double>());
        if (v.size() < 2) continue;
        const SampleSummary s = summarize(v);
        j[load][name][key] = {{"mean", s.mean}, {"ci95", {s.ci_lo, s.ci_hi}}, {"n", s.n}};
      }
    }
  return j;
}

}  // namespace elevsim
