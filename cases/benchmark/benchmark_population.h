#pragma once
// A population of cars, commissioned (elevsim benchmark --population SPEC
// --cars N). Car k (1..N) of a load is draw k of the perturbation rule
// (plugin/plant_perturbation.h) with SPEC's half-widths: the manufacturing
// and installation tolerances of cars built to one drawing. Each car is
// commissioned as an installation is (cases/controller_preparation.h,
// CarCommissioning): the identification experiment through the run's sensor
// set, on its own seed, the drawing fitted to it
// (controllers/identification/datasheet_fit.h), and every identified-basis
// law designed on that car's model with the tuned parts the maker GA-tuned
// once on the nominal car.
// Beside them, each such law's twin NAME@nominal: designed once on the nominal
// car (on the analytic model when the law has a design basis, on the nominal
// car's identification otherwise) and fitted unchanged to every car, so the
// table shows what commissioning each car buys. Laws with no model (passive,
// skyhook, ga-skyhook) run as they are; the bound (lqr-oracle) is designed on
// each car's true model and lag. Every law runs on every car over the
// evaluation seeds.
//
// Per load and law, over the cars x seeds: the mean (of the stable runs),
// median, 5th percentile and worst reduction of the acceleration RMS, with
// 95 % bootstrap intervals of the median and the 5th percentile that resample
// whole cars (analysis/bootstrap.h), and the paired difference against the
// reference law, car and seed matched, with its interval.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cases/benchmark/benchmark_report.h"
#include "cases/benchmark/benchmark_rows.h"
#include "cases/case_options.h"
#include "plugin/plant_perturbation.h"

namespace elevsim {

// car k's commissioning seed: the preparation seed + k kCarSeedStride (its
// identification on that + kIdentificationSeedOffset, its acceptance run one more)
inline constexpr uint64_t kCarSeedStride = 10000;
inline constexpr int kMaxCars = 1000;

// the laws of `names` a population commissions (needs an identified model on
// the identified basis; not an ablation, not a bound), each as NAME@nominal
std::vector<std::string> nominal_design_twins(const std::vector<std::string>& names);
// the control options a NAME@nominal row is prepared with: the analytic basis
// for a law with a design basis; the run's otherwise
ControlOptions nominal_design_control(const std::string& row, const ControlOptions& control);
// what a row is, for the tables: "designed once on the nominal car (analytic model)", ...; empty for a plain law
std::string row_note(const std::string& row);

// --drift KEY=F,...: in-service drift, the factor F > 0 on each named
// parameter of every car after its commissioning (keys of kPlantParameterInfo;
// e.g. mass=1.5,inertia=1.5 the light car loaded to the heavy car's mass,
// k2=0.7,c2=0.7 worn rollers, lag=1.2 an aged actuator); throws InputError naming --drift
PlantPerturbation parse_drift(const std::string& text);
nlohmann::json drift_json(const std::string& text, const PlantPerturbation& drift);

// benchmark.json "population": the spec, half-widths, cars, seeds and how each car is commissioned
nlohmann::json population_json(const std::string& text, const MismatchSpec& spec, int cars,
                               const std::vector<uint64_t>& seeds, uint64_t preparation_seed);

// benchmark.json "population_summary": LOAD: ROW: {mean, median, median_ci95,
// p5, p5_ci95, worst, paired_vs_reference {mean, ci95, n}, unstable_share, n,
// n_cars, ...} over the cars (draws 1..N)
nlohmann::json population_summary(const BenchmarkResults& r);
extern const char* const kPopulationSummaryUnits;

}  // namespace elevsim
