#pragma once
// A progress bar on stderr, shown only on a terminal and only once the work has
// taken more than a second.

#include <chrono>
#include <string>
#include <vector>

#include "cases/case_pipeline.h"
#include "cases/progress.h"

namespace elevsim {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();
  void update(double fraction);
  void set_label(std::string label) { label_ = std::move(label); }

 private:
  std::string label_;
  std::chrono::steady_clock::time_point start_;
  bool tty_, shown_ = false;
};

// a preparation's notes (PreparedController::notes) on stderr, each once, as
// "elevsim: note: ..."; returns them in order, each once
std::vector<std::string> print_notes(const std::vector<std::string>& notes);

// the case pipeline's progress reports (cases/progress.h) as bars on stderr
ProgressReports progress_bars();
// a case's hooks with its stages shown as bars, the simulation's under
// `simulation_label` (empty: not shown)
CaseHooks progress_bar_hooks(const std::string& simulation_label = "");

}  // namespace elevsim
