#pragma once
// What elevsim benchmark shows of its results (cases/benchmark/benchmark_report.h):
// report.md, the table on the terminal and the figures.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/atomic_output.h"
#include "analysis/gnuplot.h"
#include "cases/benchmark/benchmark_report.h"

namespace elevsim {

// report.md: first the answer (per load, the law a car can run that reduces
// the acceleration's RMS most, its lead over the runner-up paired by seed, and
// the conditions), then per load the acceleration Max / RMS reduction mean ±
// CI half width and the paired differences; links to the figures
std::string benchmark_markdown(const nlohmann::json& j, const std::vector<std::string>& figures,
                               const std::string& table = "benchmark.csv");  // the cases' table written
// the same answer and table on the terminal
void print_benchmark_table(const nlohmann::json& j);
// per load, box plots of the acceleration Max and RMS reduction per controller
// over the seeds; with draws, per load the RMS reduction against each perturbed
// parameter; with a population, per load its rows' statistics from `j`
// (benchmark_json(r): its population_summary); the names of the PNGs written
// (none without gnuplot)
std::vector<std::string> plot_benchmark(const BenchmarkResults& r, const nlohmann::json& j, OutputFolder& out);

// an effort sweep (`j`'s "effort", cases/benchmark/benchmark_effort_output.cc); each
// empty without one: the answer at the matched force (one markdown
// sentence), one load's section of report.md (the ranking at the matched
// force and the curves), the terminal table, and one load's figure's panels
// (the reduction against the RMS force per shoe and against the mean power)
std::string effort_lead(const nlohmann::json& j, const std::string& load);
std::string effort_section(const nlohmann::json& j, const std::string& load, const std::vector<std::string>& figures);
void print_effort_table(const nlohmann::json& j);
// a load change (`j`'s "load_change_summary", cases/benchmark/benchmark_load_change_output.cc);
// each empty without one: one load's section of report.md, the terminal table,
// and one load's figure's panel (each law's mean reduction in the windows after the change)
std::string load_change_section(const nlohmann::json& j, const std::string& load,
                                const std::vector<std::string>& figures);
void print_load_change_table(const nlohmann::json& j);
std::vector<Panel> load_change_panels(const BenchmarkResults& r, const std::string& load,
                                      const std::string& conditions);
std::vector<Panel> effort_panels(const nlohmann::json& j, const std::string& load, const std::string& conditions);

}  // namespace elevsim
