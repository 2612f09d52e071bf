#pragma once
// The cases of a sweep on a pool of threads: each case runs through the case
// pipeline (run_case) on its variant's shared EngineModel, and its results row
// goes to the journal and to the table as it finishes.

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "cases/case_pipeline.h"
#include "cases/sweep/sweep_spec.h"
#include "plugin/engine_model.h"

namespace elevsim {

// one compiled car per variant of the grid (load, mass, force limit), shared by its cases
struct SweepModels {
  std::map<std::string, std::unique_ptr<EngineModel>> by_key;
  static std::string key(const SweepCase& c);
  const EngineModel& of(const SweepCase& c) const { return *by_key.at(key(c)); }
};
SweepModels load_sweep_models(const SweepSpec& spec);

// the case's controller is prepared first: an identification or a GA tuning
bool case_has_preparation(const SweepCase& c);

// what the runner reports: each case's preparation and simulation (its
// CaseHooks, called from the case's thread), and each case done, with the
// counts so far (called under the runner's lock)
struct SweepHooks {
  CaseHooks each_case;
  std::function<void(size_t finished, size_t failed, size_t total)> case_done;
};

// one case of the grid as its results row (a failed case: its error); with
// keep_dir, its timeseries.csv and metrics.json in keep_dir/<id>/; `jobs`: the
// cases running at once (more than one: each GA tuning on one thread)
std::string sweep_row(const SweepCase& c, const EngineModel& engine, const std::filesystem::path& keep_dir,
                      int jobs = 1, const CaseHooks& hooks = {});

// the cases `todo` on `jobs` threads: each row into `done` and, when journal is
// not null, as "id<TAB>row" into it
void run_sweep_cases(const std::vector<const SweepCase*>& todo, const SweepModels& models, int jobs,
                     const std::filesystem::path& keep_dir, std::ostream* journal, std::map<long, std::string>& done,
                     const SweepHooks& hooks = {});

}  // namespace elevsim
