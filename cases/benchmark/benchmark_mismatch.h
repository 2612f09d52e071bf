#pragma once
// Plant mismatch in elevsim benchmark: every controller designed on the
// nominal plant, evaluated on N perturbed plants (plugin/plant_perturbation.h),
// the same N for every controller, each on the mismatch seeds (by default the
// first of --seeds). Per load and controller, of the centre-of-mass
// acceleration RMS reduction against passive on the same perturbed plant and
// seed: median, 5th percentile and worst, and the shares of the runs that go
// unstable or saturate.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cases/benchmark/benchmark_report.h"
#include "controllers/controller.h"
#include "plugin/plant_perturbation.h"

namespace elevsim {

// a command within this fraction of the force limit is saturated; a run that
// saturates on more than kSaturatedRunShare of its ticks counts as saturated
inline constexpr double kSaturationFraction = 0.999;
inline constexpr double kSaturatedRunShare = 0.01;

// KEY=V,... over the keys of kPlantParameterInfo, each key at most once,
// spaces around each part ignored: `check(j, v, item)` is called for each
// value v of parameter j as it is read (it throws its own InputError for a
// value out of its range); returns the values by PlantParameter (0 where not
// given). Throws InputError "FLAG TEXT: ..." for an empty text, an item
// without '=', an unknown or repeated key and a value that is not a number;
// `usage` ends the first two, `value_name` ("W", "F") is the V of their KEY=V
std::array<double, kPlantParameters> parse_plant_values(
    const std::string& text, const std::string& flag, const std::string& usage, const char* value_name,
    const std::function<void(int j, double v, const std::string& item)>& check);

// --mismatch KEY=W,... (or --population, `flag`): keys of kPlantParameterInfo,
// W the relative half-width in [0, 1); throws InputError naming the flag
MismatchSpec parse_mismatch(const std::string& text, const std::string& flag = "--mismatch");
// --mismatch-seeds A or A-B (A <= B), within the evaluation seeds; empty text:
// the first evaluation seed. Throws InputError naming --mismatch-seeds
std::vector<uint64_t> parse_mismatch_seeds(const std::string& text, const std::vector<uint64_t>& seeds);
// benchmark.json "mismatch": the spec as given, the half-widths, draws and seeds
nlohmann::json mismatch_json(const std::string& text, const MismatchSpec& spec, int draws,
                             const std::vector<uint64_t>& seeds);

// benchmark.json "mismatch_summary": LOAD: CONTROLLER: {median, p5, worst,
// unstable_share, saturated_share, n, ...} over the perturbed runs (draws 1..N)
nlohmann::json mismatch_summary(const BenchmarkResults& r);
extern const char* const kMismatchSummaryUnits;

// Wraps a controller and counts its ticks at or after window_start_s whose
// command reaches kSaturationFraction of the force limit on any shoe (before
// the host's limit). Counts restart with reset().
class SaturationCounter final : public Controller {
 public:
  SaturationCounter(std::unique_ptr<Controller> inner, const Forces& u_max, double window_start_s)
      : inner_(std::move(inner)), u_max_(u_max), start_s_(window_start_s) {}
  std::string name() const override { return inner_->name(); }
  std::string sensors_used() const override { return inner_->sensors_used(); }
  bool uses_truth() const override { return inner_->uses_truth(); }
  bool uses_rail_map() const override { return inner_->uses_rail_map(); }
  void reset() override;
  void compute(const Measurement& y, Forces& u) override;
  std::vector<DiagnosticColumn> diagnostic_columns() const override { return inner_->diagnostic_columns(); }
  std::string diagnostics_key() const override { return inner_->diagnostics_key(); }
  std::vector<DiagnosticValue> diagnostic_values() const override { return inner_->diagnostic_values(); }
  double design_loop_spectral_radius() const override { return inner_->design_loop_spectral_radius(); }
  double saturated_share() const { return ticks_ > 0 ? static_cast<double>(saturated_) / ticks_ : 0.0; }

 private:
  std::unique_ptr<Controller> inner_;
  Forces u_max_;
  double start_s_;
  long ticks_ = 0, saturated_ = 0;
};

}  // namespace elevsim
