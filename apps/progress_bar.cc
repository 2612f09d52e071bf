#include "apps/progress_bar.h"

#include <unistd.h>

#include <cstdio>
#include <memory>
#include <mutex>

#include "common/each_once.h"

namespace elevsim {

namespace {
std::mutex& terminal() {  // bars of preparations that run at once take turns on the line
  static std::mutex m;
  return m;
}
}  // namespace

std::vector<std::string> print_notes(const std::vector<std::string>& notes) {
  const std::vector<std::string> once = each_once(notes);
  std::lock_guard lock(terminal());
  for (const auto& n : once) std::fprintf(stderr, "elevsim: note: %s\n", n.c_str());
  return once;
}

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)), start_(std::chrono::steady_clock::now()), tty_(::isatty(2)) {}

ProgressBar::~ProgressBar() {
  std::lock_guard lock(terminal());
  if (shown_) std::fprintf(stderr, "\n");
}

void ProgressBar::update(double f) {
  if (!tty_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (elapsed < 1.0 && !shown_) return;
  shown_ = true;
  std::lock_guard lock(terminal());
  const int width = 30, fill = static_cast<int>(f * width + 0.5);
  const double eta = f > 0 ? elapsed * (1 - f) / f : 0;
  std::fprintf(stderr, "\r%-28s [%.*s%*s] %3.0f%%  %5.1f s left ", label_.c_str(), fill,
               "##############################", width - fill, "", 100 * f, eta);
  std::fflush(stderr);
}

ProgressReports progress_bars() {
  return [](const std::string& label) {
    auto bar = std::make_shared<ProgressBar>(label);
    return ProgressReport([bar](double f) { bar->update(f); });
  };
}

CaseHooks progress_bar_hooks(const std::string& simulation_label) {
  CaseHooks h;
  h.progress = progress_bars();
  h.simulation_label = simulation_label;
  return h;
}

}  // namespace elevsim
