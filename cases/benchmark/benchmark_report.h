#pragma once
// The files of elevsim benchmark: every case (load, controller, evaluation
// seed), and over the seeds the mean, sample std and 95 % Student-t interval
// of each reduction against passive, and the paired differences against
// im-smc (seed by seed).

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace elevsim {

// the centre-of-mass acceleration of a run after a load change (--load-change T,
// cases/benchmark/benchmark_load_change.h): its RMS over [T, end], over the first
// seconds after T and over the last third of [T, end] (m/s^2), and over
// windows from T on (m/s^2)
struct ChangeRecord {
  double after_rms = 0, just_after_rms = 0, steady_rms = 0;
  std::vector<double> window_rms;
  // the same law and design on the changed car from the start, same seed: its
  // windows and its RMS over the first seconds after T (the recovery's reference)
  std::vector<double> reference_window_rms;
  double reference_just_after_rms = 0;
};

struct BenchmarkCase {
  long id = 0;  // position in (load, controller, draw, seed) order
  std::string load, controller;
  uint64_t seed = 0;
  int draw = 0;                     // 0: the nominal plant; 1..N: a perturbed plant (--mismatch)
  nlohmann::json plant;             // the plant simulated: plant_json, SI
  nlohmann::json plant_factors;     // the draw's factors on the nominal values
  bool unstable = false;            // a perturbed run the engine stopped (SimulationError): no indicators
  std::string failure;              // its message
  bool design_failed = false;       // unstable because the law could not be designed on a car's commissioned model
  double saturated_tick_share = 0;  // control ticks in the window with a command |u_i| >= 0.999 u_max
  // the law's loop on its own design model (Controller::design_loop_spectral_radius); NaN: none
  double design_spectral_radius = std::numeric_limits<double>::quiet_NaN();
  double late_rms = 0;        // RMS of x_c'' over the last third of the window (m/s^2)
  bool oscillating = false;   // a sustained oscillation (sustained_oscillation), set by compute_reductions
  nlohmann::json indicators;  // as metrics.json: vibration and actuator metrics
  nlohmann::json reduction;   // INDICATOR: {max, rms}: 100 (1 - case / passive on the draw and seed) (%)
  // a load change during the run (--load-change, cases/benchmark/benchmark_load_change.h):
  // the record after it (and its reference run's), and, set by
  // compute_reductions, the reductions after it against the passive case and
  // the recovery time against the reference; empty without one
  ChangeRecord change;
  nlohmann::json load_change;
};

// a run that did not diverge but settled into an oscillation: over the last
// third of the window its acceleration RMS is above the passive car's on the
// same plant and seed, or its command is at the force limit on more than
// kOscillationSaturatedShare of the window's ticks
inline constexpr double kOscillationSaturatedShare = 0.5;
bool sustained_oscillation(double late_rms, double passive_late_rms, double saturated_tick_share);

struct BenchmarkResults {
  std::vector<std::string> loads, controllers;  // controllers: the baseline first
  std::string baseline = "passive";             // the reductions are against it
  std::string paired_reference;                 // the paired differences are against it (--reference; the paper's law)
  std::vector<uint64_t> seeds;                  // evaluation seeds, ascending
  std::string design_model = "identified";      // what lqg, ga-lqr (and ga-smc's GA) were designed on
  nlohmann::json preparation;                   // preparation seed and what each load prepared
  nlohmann::json settings;                      // rail, duration, window, control
  std::vector<BenchmarkCase> cases;             // sorted by id
  // plant mismatch (--mismatch, --draws): the spec ({} without), the draws
  // 1..draws and the seeds each draw runs on
  nlohmann::json mismatch = nlohmann::json::object();
  int draws = 0;
  std::vector<uint64_t> mismatch_seeds;
  // a commissioned population (--population, --cars: cases/benchmark/benchmark_population.h):
  // the draws are its cars, each commissioned, on mismatch_seeds (every evaluation seed)
  bool population = false;
  nlohmann::json population_spec = nlohmann::json::object();  // population_json
  nlohmann::json population_cars = nlohmann::json::object();  // LOAD: [each car's draw, plant and commissioning]
  // an effort sweep (--effort-sweep, cases/benchmark/benchmark_effort.h): its rows, run
  // beside those of `controllers` on the nominal plant and every seed; its
  // scales and its matched RMS force per shoe (N); no rows: no sweep
  std::vector<std::string> effort_rows;
  std::vector<double> effort_scales;
  double matched_force_n = 0;
  // --load-change: LOAD: {time_s, car_mass_kg, car_inertia_kgm2, to} (the car from T on); empty: none
  nlohmann::json load_change = nlohmann::json::object();
};

// fills every case's reduction from the passive case of its load, draw and
// seed (none for an unstable case, or when that passive case was unstable)
void compute_reductions(BenchmarkResults& r);

// benchmark.json: design_model, seeds, preparation, cases, summary, summary_values,
// paired_vs_reference (each controller minus paired_reference), settings and units; the
// summaries are of the nominal plant (draw 0); with draws, mismatch and
// mismatch_summary (cases/benchmark/benchmark_mismatch.h)
nlohmann::json benchmark_json(const BenchmarkResults& r);
// the SI unit of a benchmark.csv column, by its name ("1" for a count, an index or a share)
std::string benchmark_csv_unit(const std::string& column);
// benchmark.csv: one row per case, SI units and % in the headers
std::string benchmark_csv(const BenchmarkResults& r);
}  // namespace elevsim
