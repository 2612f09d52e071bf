#include "cases/benchmark/benchmark_mismatch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <tuple>

#include "analysis/bootstrap.h"
#include "common/input_error.h"

namespace elevsim {

const char* const kMismatchSummaryUnits =
    "over the perturbed runs (draws 1..N on the mismatch seeds) of each load and controller, of the "
    "acceleration RMS reduction_percent (%) against passive on the same plant and seed: median, p5 (5th "
    "percentile) and worst (minimum), linear interpolation between order statistics; an unstable run "
    "(the engine stopped it: MuJoCo reset, a non-finite value, the car beyond its bounds) has no reduction "
    "and ranks below every stable one, and a statistic that falls on or next to one is null (worst is null "
    "whenever a run went unstable); unstable_share: unstable runs / n, counting the runs that settled into a "
    "sustained oscillation (sustained_oscillation; n_oscillating of them, ranked by their reduction); "
    "saturated_share: stable runs whose "
    "saturated_tick_share exceeds 0.01 / n; n: the runs with a stable passive run on their plant and seed "
    "(n_no_reference: those without, left out)";

namespace {

std::string trim(std::string s) {
  while (!s.empty() && s.front() == ' ') s.erase(s.begin());
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

std::string keys() {
  std::string k;
  for (const auto& p : kPlantParameterInfo) k += std::string(k.empty() ? "" : ", ") + p.key;
  return k;
}

bool whole(const std::string& s) {
  return !s.empty() && s.size() <= 15 && s.find_first_not_of("0123456789") == std::string::npos;
}

// the q-quantile of values sorted ascending, -inf standing for an unstable
// run; null when it falls on or next to one
nlohmann::json quantile(const std::vector<double>& v, double q) {
  if (v.empty()) return nullptr;
  const double x = sorted_quantile(v, q);
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

}  // namespace

std::array<double, kPlantParameters> parse_plant_values(
    const std::string& text, const std::string& flag, const std::string& usage, const char* value_name,
    const std::function<void(int j, double v, const std::string& item)>& check) {
  std::array<double, kPlantParameters> values{};
  std::array<bool, kPlantParameters> seen{};
  size_t start = 0;
  if (trim(text).empty()) throw InputError(flag + ": empty; " + usage);
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = trim(text.substr(start, comma - start));
    start = comma + 1;
    const size_t eq = item.find('=');
    if (eq == std::string::npos)
      throw InputError(flag + " " + text + ": '" + item + "' is not KEY=" + value_name + "; " + usage);
    const std::string key = trim(item.substr(0, eq)), value = trim(item.substr(eq + 1));
    int j = 0;
    while (j < kPlantParameters && key != kPlantParameterInfo[j].key) ++j;
    if (j == kPlantParameters)
      throw InputError(flag + " " + text + ": unknown parameter '" + key + "' (use " + keys() + ")");
    if (seen[j]) throw InputError(flag + " " + text + ": '" + key + "' given twice");
    seen[j] = true;
    double v = 0;
    size_t end = 0;
    try {
      v = std::stod(value, &end);
    } catch (const std::exception&) {
      end = 0;
    }
    if (value.empty() || end != value.size())
      throw InputError(flag + " " + text + ": '" + value + "' for " + key + " is not a number");
    values[j] = v;
    check(j, v, value);
  }
  return values;
}

MismatchSpec parse_mismatch(const std::string& text, const std::string& flag) {
  const std::string usage = "KEY=W,... with KEY in " + keys() +
                            " and W a relative half-width in [0, 1), e.g. "
                            "mass=0.3,k2=0.3";
  MismatchSpec spec;
  parse_plant_values(text, flag, usage, "W", [&](int j, double w, const std::string&) {
    spec.half_width[j] = w;
    try {
      spec.validate();
    } catch (const std::invalid_argument& e) {
      throw InputError(flag + " " + text + ": " + e.what());
    }
  });
  return spec;
}

std::vector<uint64_t> parse_mismatch_seeds(const std::string& text, const std::vector<uint64_t>& seeds) {
  if (text.empty()) return {seeds.front()};
  const std::string usage = "--mismatch-seeds " + text + ": A or A-B with integers A <= B within --seeds " +
                            std::to_string(seeds.front()) + "-" + std::to_string(seeds.back());
  const size_t dash = text.find('-');
  const std::string a = text.substr(0, dash), b = dash == std::string::npos ? a : text.substr(dash + 1);
  if (!whole(a) || !whole(b)) throw InputError(usage);
  const uint64_t first = std::stoull(a), last = std::stoull(b);
  if (first > last || first < seeds.front() || last > seeds.back()) throw InputError(usage);
  std::vector<uint64_t> v;
  for (uint64_t k = first; k <= last; ++k) v.push_back(k);
  return v;
}

nlohmann::json mismatch_json(const std::string& text, const MismatchSpec& spec, int draws,
                             const std::vector<uint64_t>& seeds) {
  nlohmann::json w = nlohmann::json::object();
  for (int j = 0; j < kPlantParameters; ++j) w[kPlantParameterInfo[j].key] = spec.half_width[j];
  return {{"spec", text},
          {"relative_half_width", w},
          {"draws", draws},
          {"seeds", seeds},
          {"distribution", "factor uniform in [1 - w, 1 + w] per parameter, one factor for the four shoes"},
          {"design",
           "every controller is designed and prepared on the nominal plant (draw 0), its actuator lag "
           "included"},
          {"saturated_threshold",
           {{"command_fraction_of_force_limit", kSaturationFraction}, {"tick_share", kSaturatedRunShare}}}};
}

nlohmann::json mismatch_summary(const BenchmarkResults& r) {
  nlohmann::json out = nlohmann::json::object();
  std::map<std::tuple<std::string, int, uint64_t>, bool> reference;  // passive stable on (load, draw, seed)
  for (const auto& c : r.cases)
    if (c.controller == r.baseline && c.draw > 0) reference[{c.load, c.draw, c.seed}] = !c.unstable;
  for (const auto& load : r.loads)
    for (const auto& name : r.controllers) {
      if (name == r.baseline) continue;
      std::vector<double> v;
      int n = 0, unstable = 0, oscillating = 0, saturated = 0, no_reference = 0;
      for (const auto& c : r.cases) {
        if (c.load != load || c.controller != name || c.draw == 0) continue;
        const auto it = reference.find({c.load, c.draw, c.seed});
        if (it == reference.end() || !it->second) {
          ++no_reference;
          continue;
        }
        ++n;
        if (c.unstable || c.oscillating) {  // diverged, or settled into an oscillation
          ++unstable;
          if (c.oscillating) ++oscillating;
          v.push_back(c.unstable ? -std::numeric_limits<double>::infinity()
                                 : c.reduction["acceleration"]["rms"].get<double>());
          continue;
        }
        if (c.saturated_tick_share > kSaturatedRunShare) ++saturated;
        v.push_back(c.reduction["acceleration"]["rms"].get<double>());
      }
      std::sort(v.begin(), v.end());
      out[load][name] = {{"median", quantile(v, 0.5)},
                         {"p5", quantile(v, 0.05)},
                         {"worst", quantile(v, 0.0)},
                         {"unstable_share", n > 0 ? static_cast<double>(unstable) / n : 0.0},
                         {"saturated_share", n > 0 ? static_cast<double>(saturated) / n : 0.0},
                         {"n", n},
                         {"n_unstable", unstable},
                         {"n_oscillating", oscillating},
                         {"n_saturated", saturated},
                         {"n_no_reference", no_reference}};
    }
  return out;
}

void SaturationCounter::reset() {
  inner_->reset();
  ticks_ = saturated_ = 0;
}

void SaturationCounter::compute(const Measurement& y, Forces& u) {
  inner_->compute(y, u);
  if (y.t < start_s_ - 1e-9) return;
  ++ticks_;
  for (int i = 0; i < kShoes; ++i)
    if (std::abs(u[i]) >= kSaturationFraction * u_max_[i]) {
      ++saturated_;
      return;
    }
}

}  // namespace elevsim
