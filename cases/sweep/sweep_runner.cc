#include "cases/sweep/sweep_runner.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>

#include "analysis/atomic_output.h"
#include "analysis/csv_table.h"
#include "analysis/vibration_metrics.h"
#include "cases/case_pipeline.h"
#include "cases/sweep/sweep_results.h"
#include "controllers/controller_registry.h"

namespace elevsim {

std::string SweepModels::key(const SweepCase& c) {
  const LoadCase& l = c.description.car.load;
  return l.load + "/" + csv_number(l.mass_kg) + "/" + csv_number(l.force_limit_n);
}

SweepModels load_sweep_models(const SweepSpec& spec) {
  SweepModels models;
  for (const auto& c : spec.cases) {
    auto& slot = models.by_key[SweepModels::key(c)];
    if (!slot) slot = std::make_unique<EngineModel>(load_engine(c.description.car));
  }
  return models;
}

bool case_has_preparation(const SweepCase& c) {
  return needs_preparation(controller_entry(c.description.controller), c.description.control.design_model);
}

std::string sweep_row(const SweepCase& c, const EngineModel& engine, const std::filesystem::path& keep_dir, int jobs,
                      const CaseHooks& hooks) {
  std::vector<std::string> out;
  try {
    CaseDescription d = c.description;
    if (jobs > 1) d.preparation.ga.threads = 1;  // the cases fill the cores
    const CaseResult r = run_case(engine, d, hooks);
    const nlohmann::json &m = r.indicators, &act = r.actuator;
    if (!keep_dir.empty()) {  // --keep-timeseries: the case's own files
      const std::filesystem::path dir = keep_dir / std::to_string(c.id);
      std::filesystem::create_directories(dir);
      write_file_atomically(dir / "timeseries.csv", to_csv(r.timeseries));
      nlohmann::json mm = m;
      mm.update(act);
      write_file_atomically(dir / "metrics.json", mm.dump(2) + "\n");
    }
    for (const MetricSource& k : metric_sources())
      for (const char* s : {"max", "rms", "fp"}) out.push_back(csv_number(m[k.key][s].get<double>()));
    const auto& f = m["ride_quality"]["floor"];
    out.push_back(csv_number(f["max_pk_pk"].get<double>()));
    out.push_back(csv_number(f["a95_pk_pk"].get<double>()));
    out.push_back(csv_number(f["wd_rms"].get<double>()));
    out.push_back(csv_number(act["force"]["max"].get<double>()));
    out.push_back(csv_number(act["force"]["rms"].get<double>()));
    out.push_back(csv_number(act["power_w"].get<double>()));
    out.push_back("ok");
    out.push_back("");
  } catch (const std::exception& e) {
    out.assign(indicator_columns().size() - 2, "");
    out.push_back("failed");
    out.push_back(e.what());
  }
  std::string row;
  for (const auto& v : c.parameters) row += csv_field(v) + ",";
  for (size_t i = 0; i < out.size(); ++i) row += csv_field(out[i]) + (i + 1 < out.size() ? "," : "");
  return row;
}

void run_sweep_cases(const std::vector<const SweepCase*>& todo, const SweepModels& models, int jobs,
                     const std::filesystem::path& keep_dir, std::ostream* journal, std::map<long, std::string>& done,
                     const SweepHooks& hooks) {
  std::mutex mutex;
  std::atomic<size_t> next{0};
  size_t finished = 0, failed_so_far = 0;
  auto worker = [&] {
    for (size_t i = next++; i < todo.size(); i = next++) {
      const SweepCase& c = *todo[i];
      const std::string row = sweep_row(c, models.of(c), keep_dir, jobs, hooks.each_case);
      std::lock_guard lock(mutex);
      if (journal) {
        *journal << c.id << '\t' << row << '\n';
        journal->flush();
      }
      done[c.id] = row;
      ++finished;
      if (row_failed(row)) ++failed_so_far;
      if (hooks.case_done) hooks.case_done(finished, failed_so_far, todo.size());
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::min<int>(jobs, std::max<size_t>(1, todo.size())); ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
}

}  // namespace elevsim
