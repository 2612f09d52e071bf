#include "cases/benchmark/benchmark_effort.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <stdexcept>

#include "analysis/seed_statistics.h"
#include "common/number_text.h"
#include "controllers/controller_registry.h"

namespace elevsim {

const char* const kEffortUnits =
    "scales: the effort knob's factors k (1); matched_force_n: N RMS per shoe; knobs: what k scales in each law; "
    "curves: LOAD: LAW: one point per scale, ascending: row, scale (1), force_rms_n (N, RMS over the four shoes and "
    "the window), power_w (W, mean of sum |u_i v_i|), rms_reduction_percent (%, of the acceleration RMS against "
    "passive on the same seed), each {mean, ci95} over the seeds (Student's t), saturated_tick_share (mean over the "
    "seeds, 0..1), n (stable seeds), n_stopped (runs the engine stopped), design_failed (the reason, when the law "
    "cannot be designed at that scale; the curve goes without the point); matched: LOAD: LAW: rms_reduction_percent at "
    "matched_force_n, interpolated "
    "linearly seed by seed on the first segment of that seed's curve (scales ascending) whose forces bracket it, "
    "{mean, ci95, n}, and paired_vs_reference (the law minus paired_reference at the same force and seed, "
    "percentage points, > 0: the law reduces more, {mean, ci95, n}), bracket_span_points (the mean over the seeds "
    "of the reductions' difference across the segment the value was read on, points: above about 10 the curve bends "
    "between two scales and a finer sweep reads it better); null with a reason when a seed's curve does not "
    "reach the force or a run on it was stopped";

std::vector<double> effort_scales(int n) {
  if (n < 2) throw std::invalid_argument("an effort sweep needs at least two scales");
  std::vector<double> k;
  const double span = std::log(kEffortScaleMax / kEffortScaleMin);
  for (int i = 0; i < n; ++i)
    k.push_back(std::strtod(number_text(kEffortScaleMin * std::exp(span * i / (n - 1)), 3).c_str(), nullptr));
  return k;
}

std::vector<std::string> effort_laws(const std::vector<std::string>& names) {
  std::vector<std::string> laws;
  for (const auto& n : names) {
    if (!is_controller(n)) continue;  // a variant row (NAME@...) has no curve of its own
    const ControllerEntry& e = controller_entry(n);
    if (has_effort_knob(e) && !e.baseline && !e.ablation) laws.push_back(n);
  }
  return laws;
}

std::vector<std::string> effort_rows(const std::vector<std::string>& names, const std::vector<double>& scales) {
  std::vector<std::string> rows;
  for (const auto& law : effort_laws(names))
    for (double k : scales)
      if (k != 1.0) rows.push_back(effort_row(law, k));
  return rows;
}

std::optional<std::pair<size_t, size_t>> bracket_of(const std::vector<std::pair<double, double>>& points, double at) {
  for (size_t i = 0; i < points.size(); ++i) {
    if (points[i].first == at) return std::make_pair(i, i);
    if (i + 1 == points.size()) break;
    const double x0 = points[i].first, x1 = points[i + 1].first;
    if ((x0 < at && at < x1) || (x1 < at && at < x0)) return std::make_pair(i, i + 1);
  }
  return std::nullopt;
}

std::optional<double> value_at(const std::vector<std::pair<double, double>>& points, double at) {
  const auto b = bracket_of(points, at);
  if (!b) return std::nullopt;
  const auto [x0, y0] = points[b->first];
  if (b->first == b->second) return y0;
  const auto [x1, y1] = points[b->second];
  return y0 + (y1 - y0) * (at - x0) / (x1 - x0);
}

namespace {

nlohmann::json mean_ci(const std::vector<double>& v) {
  if (v.size() < 2) return nullptr;
  const SampleSummary s = summarize(v);
  return {{"mean", s.mean}, {"ci95", {s.ci_lo, s.ci_hi}}, {"n", s.n}};
}

// one law's curve on one load: its rows by scale, ascending (the law itself at 1)
std::vector<std::pair<double, std::string>> curve_rows(const BenchmarkResults& r, const std::string& law) {
  std::vector<std::pair<double, std::string>> rows = {{1.0, law}};
  for (const auto& row : r.effort_rows)
    if (row.rfind(law + kEffortInfix, 0) == 0) rows.emplace_back(effort_scale_of(row), row);
  std::sort(rows.begin(), rows.end());
  return rows;
}

struct Point {
  double force = 0, power = 0, reduction = 0, saturated = 0;
};

// the (load, row) cases on the nominal plant, by seed; unstable ones or those
// without a reduction left out and counted in `stopped`, those of a row that
// could not be designed in `failed` (with the reason)
std::map<uint64_t, Point> points_by_seed(const BenchmarkResults& r, const std::string& load, const std::string& row,
                                         size_t& stopped, std::string* failed = nullptr) {
  std::map<uint64_t, Point> p;
  for (const auto& c : r.cases) {
    if (c.load != load || c.controller != row || c.draw != 0) continue;
    if (c.design_failed) {
      if (failed) *failed = c.failure;
      continue;
    }
    if (c.unstable || !c.reduction.contains("acceleration")) {
      ++stopped;
      continue;
    }
    p[c.seed] = {c.indicators["force"]["rms"].get<double>(), c.indicators["power_w"].get<double>(),
                 c.reduction["acceleration"]["rms"].get<double>(), c.saturated_tick_share};
  }
  return p;
}

// the law's reduction at force f on each seed (seed order); empty with `why`
// set when a seed has none; `span`: the mean over the seeds of the reductions'
// difference across the segment each was read on (points)
SeedValues matched_by_seed(const BenchmarkResults& r, const std::string& load, const std::string& law, double f,
                           std::string& why, double& span) {
  std::vector<std::map<uint64_t, Point>> curve;
  size_t stopped = 0;
  for (const auto& [k, row] : curve_rows(r, law)) {
    std::string failed;  // a scale the law cannot be designed at: the curve goes without it
    auto points = points_by_seed(r, load, row, stopped, &failed);
    if (failed.empty()) curve.push_back(std::move(points));
  }
  if (stopped > 0) {
    why = "a run on its curve was stopped";
    return {};
  }
  SeedValues v;
  for (uint64_t seed : r.seeds) {
    std::vector<std::pair<double, double>> pts;
    for (const auto& by_seed : curve) pts.emplace_back(by_seed.at(seed).force, by_seed.at(seed).reduction);
    const std::optional<double> y = value_at(pts, f);
    if (const auto b = bracket_of(pts, f))
      span += std::abs(pts[b->second].second - pts[b->first].second) / static_cast<double>(r.seeds.size());
    if (!y) {
      double lo = pts.front().first, hi = lo;
      for (const auto& [x, _] : pts) lo = std::min(lo, x), hi = std::max(hi, x);
      why = "on seed " + std::to_string(seed) + " its curve spans " + number_text(lo, 3) + " to " + number_text(hi, 3) +
            " N RMS per shoe";
      return {};
    }
    v.emplace_back(seed, *y);
  }
  return v;
}

}  // namespace

nlohmann::json effort_json(const BenchmarkResults& r) {
  nlohmann::json j = {{"scales", r.effort_scales},
                      {"matched_force_n", r.matched_force_n},
                      {"knobs", nlohmann::json::object()},
                      {"curves", nlohmann::json::object()},
                      {"matched", nlohmann::json::object()}};
  const std::vector<std::string> laws = effort_laws(r.controllers);
  for (const auto& law : laws) j["knobs"][law] = controller_entry(law).effort_knob;
  for (const auto& load : r.loads) {
    for (const auto& law : laws) {
      nlohmann::json curve = nlohmann::json::array();
      for (const auto& [k, row] : curve_rows(r, law)) {
        size_t stopped = 0;
        std::string failed;
        std::vector<double> f, p, red, sat;
        for (const auto& [seed, x] : points_by_seed(r, load, row, stopped, &failed))
          f.push_back(x.force), p.push_back(x.power), red.push_back(x.reduction), sat.push_back(x.saturated);
        double sat_mean = 0;
        for (double s : sat) sat_mean += s / static_cast<double>(sat.size());
        curve.push_back({{"row", row},
                         {"scale", k},
                         {"force_rms_n", mean_ci(f)},
                         {"power_w", mean_ci(p)},
                         {"rms_reduction_percent", mean_ci(red)},
                         {"saturated_tick_share", sat.empty() ? nlohmann::json(nullptr) : nlohmann::json(sat_mean)},
                         {"n", red.size()},
                         {"n_stopped", stopped}});
        if (!failed.empty()) curve.back()["design_failed"] = failed;
      }
      j["curves"][load][law] = curve;
    }
    const bool has_ref = std::find(laws.begin(), laws.end(), r.paired_reference) != laws.end();
    std::string ref_why;
    double ref_span = 0;
    const SeedValues ref =
        has_ref ? matched_by_seed(r, load, r.paired_reference, r.matched_force_n, ref_why, ref_span) : SeedValues{};
    for (const auto& law : laws) {
      std::string why;
      double span = 0;
      const SeedValues v = matched_by_seed(r, load, law, r.matched_force_n, why, span);
      if (v.empty()) {
        j["matched"][load][law] = {{"rms_reduction_percent", nullptr}, {"reason", why}};
        continue;
      }
      std::vector<double> x;
      for (const auto& [seed, y] : v) x.push_back(y);
      nlohmann::json m = {{"rms_reduction_percent", mean_ci(x)}, {"bracket_span_points", span}};
      if (law != r.paired_reference && !ref.empty()) {
        const SampleSummary d = paired_difference(v, ref);
        m["paired_vs_reference"] = {{"mean", d.mean}, {"ci95", {d.ci_lo, d.ci_hi}}, {"n", d.n}};
      }
      j["matched"][load][law] = m;
    }
  }
  return j;
}

}  // namespace elevsim
