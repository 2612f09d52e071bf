#pragma once
// elevsim benchmark's cases, run: each load's controllers prepared once on the
// preparation rail (the loads at once), its plants (the nominal one and the
// perturbed ones of --mismatch, each on a model of its own), and every case
// (load, controller, plant, seed) on a pool of threads, each with its own
// mjData and controller. No flags, no printing.

#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "analysis/vibration_metrics.h"
#include "cases/benchmark/benchmark_mismatch.h"
#include "cases/benchmark/benchmark_report.h"
#include "cases/case_pipeline.h"
#include "plugin/plant_perturbation.h"

namespace elevsim {

// what every case of a benchmark shares
struct BenchmarkSettings {
  ControlOptions control;
  RailOptions rail;                // each case's seed is its own
  PreparationOptions preparation;  // --identified (one load) and the tuned parts' files, for every load
  double duration_s = 30;          // each case's record (s)
  double warmup_s = kDefaultWarmup_s;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));  // parallel cases
  int draws = 0;                                                                   // perturbed plants (--mismatch)
  // the draws are a population's cars (--population): each commissioned
  // (commission_cars), the bound designed on each car's truth
  bool commission = false;
  // --drift: every car of the population after its commissioning (factors; 1: none)
  PlantPerturbation drift;
};

// a plant of the study: draw 0 the nominal one, 1..N perturbed
struct Plant {
  PlantPerturbation perturbation;
  std::unique_ptr<EngineModel> engine;  // null for draw 0: the load's own
  // a population's car after its in-service drift (--drift): what the cases
  // simulate; null: `engine` itself (the car as commissioned)
  std::unique_ptr<EngineModel> drifted;
  double actuator_lag_s = 0;         // the host's lag (the designs keep the nominal one), after any drift
  nlohmann::json json, factors;      // the plant simulated (after any drift); the draw's factors
  nlohmann::json commissioned_json;  // a drifted car's plant as it was commissioned
  // a population's car: its laws as commissioned on it (by row), and what its
  // commissioning identified; empty: the load's preparations
  std::map<std::string, PreparedController> commissioned;
  nlohmann::json commissioning;
};

struct PreparedLoad {
  std::unique_ptr<EngineModel> engine;  // one shared mjModel per load, and per perturbed plant
  std::map<std::string, PreparedController> prepared;
  std::vector<Plant> plants;  // by draw
  LoadChange load_change;     // --load-change: the car from its time on (every case of the load); none by default
};

// told the cases finished and their number, after each case
using CasesDone = std::function<void(size_t finished, size_t total)>;

// the loads' controllers at once, on s.jobs: each load's preparation is
// deterministic on its own, so the order they finish in changes nothing; the
// first load's error is thrown first, as when they ran in turn
void prepare_loads(const std::vector<std::string>& order, const BenchmarkSettings& s,
                   const std::vector<std::string>& names, const RailOptions& prep_rail,
                   std::map<std::string, PreparedLoad>& loads, const ProgressReports& progress);
// one load's plants: the nominal one (draw 0) and the perturbed ones, each on a model of its own
void make_plants(const std::string& load, const BenchmarkSettings& s, const MismatchSpec& spec, PreparedLoad& p);
// every car of every load commissioned (s.commission): the laws of `names` that
// need an identified model on car k's own identification (its rail seed
// prep_rail.seed + k kCarSeedStride), on s.jobs threads; told each car done
void commission_cars(const std::vector<std::string>& order, const BenchmarkSettings& s,
                     const std::vector<std::string>& names, const RailOptions& prep_rail,
                     std::map<std::string, PreparedLoad>& loads, const CasesDone& progress = {});
// benchmark.json's population_cars of one load: per car (draw 1..N) its
// draw's factors, its plant as commissioned, its drifted plant when it
// drifted, and its commissioning
nlohmann::json population_cars_json(const PreparedLoad& p);
// the cases on s.jobs threads; the first failure stops the others and is thrown here
void run_cases(std::vector<BenchmarkCase>& cases, const std::map<std::string, PreparedLoad>& loads,
               const BenchmarkSettings& s, const CasesDone& progress = {});

}  // namespace elevsim
