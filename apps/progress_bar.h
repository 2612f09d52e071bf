#pragma once
// A progress bar on stderr, shown only on a terminal and only once the work has
// taken more than a second.

#include <chrono>
#include <string>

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

// the case pipeline's progress reports (cases/progress.h) as bars on stderr
ProgressReports progress_bars();

}  // namespace elevsim
