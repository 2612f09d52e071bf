#pragma once
// elevsim benchmark as two calls. plan_benchmark checks what a benchmark asks
// for (a BenchmarkRequest: its flags' values) and lays the study out: the
// seeds, the rows (the baseline first, a population's NAME@nominal twins, an
// effort sweep's NAME@effort=K), the plants and their seeds, every InputError
// before any work. run_benchmark then prepares each load (the loads at once),
// makes its plants, commissions a population's cars, runs every case on the
// jobs' threads and takes the reductions. No flags, no printing: the stages'
// messages, the preparations' notes and the progress go to the caller's hooks.

#include <functional>
#include <string>
#include <vector>

#include "cases/benchmark/benchmark_effort.h"
#include "cases/benchmark/benchmark_runner.h"

namespace elevsim {

// what a benchmark asks for, as its flags give it (apps/cmd_benchmark.cc)
struct BenchmarkRequest {
  CarOptions car;
  std::string loads = "both";  // light, heavy or both
  BenchmarkSettings settings;  // the control, rail, preparation files, record, jobs and draws of every case
  std::string controllers = controller_list_where(&ControllerEntry::in_benchmark);  // comma-separated
  std::string seeds = "1-20";                                                       // A-B
  // the paired differences are each controller minus it; empty: the paper's law, when it runs
  std::string reference;
  uint64_t preparation_seed = 1000000;
  std::string mismatch;                             // KEY=W,...: perturbed plants
  std::string mismatch_seeds;                       // A[-B]
  std::string population;                           // KEY=W,...: a commissioned population of cars
  int cars = 0;                                     // the population's cars per load
  std::string drift;                                // KEY=F,...: every car after its commissioning
  int effort_sweep = 0;                             // each law's effort knob over this many scales; 0: none
  double matched_force_n = kDefaultMatchedForce_n;  // the RMS force per shoe the sweep compares at (N)
  double load_change_s = -1;                        // the other load from this time on (s); < 0: none
};

// a population's default laws: the benchmark's, without the ablations
std::string population_controllers();

// the study laid out: the results' plan (loads, rows, seeds, reference,
// settings known before any work), the settings every case shares (a
// population's cars as its draws), the perturbations' rule and the rows
struct BenchmarkPlan {
  BenchmarkResults results;
  BenchmarkSettings settings;
  MismatchSpec spec;
  std::vector<std::string> names;  // the controllers' rows, the baseline first (without an effort sweep's)
};

// throws InputError naming the flag for anything the study cannot run
BenchmarkPlan plan_benchmark(const BenchmarkRequest& request);

struct BenchmarkHooks {
  std::function<void(const std::string&)> say;   // a stage's one-line message
  std::function<void(const std::string&)> note;  // a preparation's note, each once
  ProgressReports preparation;                   // the preparations' stages
  // the progress of a stage of many cases ("commissioning cars", "benchmark
  // cases"), opened when the stage starts; empty: none
  std::function<CasesDone(const std::string& stage)> cases;
};

// the plan prepared and run: plan.results gets its preparation, plants, cases and reductions
void run_benchmark(const BenchmarkRequest& request, BenchmarkPlan& plan, const BenchmarkHooks& hooks = {});

}  // namespace elevsim
