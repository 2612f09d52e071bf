#pragma once
// elevsim compare's work, without flags or printing: every controller on each
// load's car on the same rail (the loads at once, the controllers of a car in
// turn, sharing one identification), each case's row of indicators, the
// reductions against the passive car, and comparison.json.

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/csv_table.h"
#include "cases/case_pipeline.h"

namespace elevsim {

// one controller's run, as compare's tables and figures read it
struct ComparedCase {
  std::string controller;
  Table ts;
  nlohmann::json row;
};

// one load's car and its cases, run
struct LoadCars {
  std::string load;
  std::unique_ptr<EngineModel> engine;
  std::vector<ComparedCase> cases;
  nlohmann::json preparation;      // by controller; null: nothing prepared
  std::vector<std::string> notes;  // the preparations' (PreparedController::notes)
};

// what the study reports: each case's progress (by its label, "light car,
// im-smc") and each load's notes, once each, as they come
struct CompareHooks {
  std::function<CaseHooks(const std::string& label)> each_case;
  std::function<void(const std::vector<std::string>& notes)> notes;
};

// every controller on each car in `cars` (their load and engine set), the loads
// at once, each GA on the machine's threads; each load's cases are
// deterministic on their own, and the first load's error is thrown first, as
// when they ran in turn
void run_loads(const CaseDescription& base, const std::vector<std::string>& names, std::vector<LoadCars>& cars,
               const CompareHooks& hooks = {});

// each controlled case's reduction against the passive car (the load's first
// case), per centre-of-mass indicator and statistic (%)
nlohmann::json reductions(const std::vector<ComparedCase>& cases);

// comparison.json: every case's row, the reductions, the preparations and
// notes, the rail, the window, the control settings and the units
nlohmann::json comparison_json(const CaseDescription& base, const std::vector<LoadCars>& cars,
                               const nlohmann::json& reduction, const nlohmann::json& control_settings);

}  // namespace elevsim
