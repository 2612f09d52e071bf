// elevsim benchmark: every controller on the same evaluation seeds (rail and
// sensor noise), light and heavy car, and every number with its spread over
// the seeds. The controllers are prepared (GA-LQR tuning, IM-SMC
// identification) once per load, on a preparation seed that is never an
// evaluation seed. With --mismatch and --draws, the same controllers also run
// on perturbed plants (cases/benchmark/benchmark_mismatch.h). The study itself is
// cases/benchmark/benchmark_study.h; this file holds its flags and writes its results.
#include <cstdio>
#include <memory>

#include "analysis/atomic_output.h"
#include "apps/commands.h"
#include "apps/common_options.h"
#include "apps/flag_checks.h"
#include "apps/progress_bar.h"
#include "apps/table_output.h"
#include "cases/benchmark/benchmark_output.h"
#include "cases/benchmark/benchmark_population.h"
#include "cases/benchmark/benchmark_study.h"
#include "common/input_error.h"
#include "common/number_text.h"

namespace elevsim {

namespace {

struct BenchmarkArgs {
  BenchmarkRequest request;  // what the flags below ask for (cases/benchmark/benchmark_study.h)
  std::string trip;          // --trip: every case a whole trip through the shaft
  std::string out = "elevsim-benchmark";
  bool overwrite = false;      // --overwrite: replace a results folder (file) that --out names
  std::string format = "csv";  // --format: benchmark.csv or benchmark.mat
};

// the terminal's hooks: the stages' messages on stdout, the notes and the
// progress bars on stderr
BenchmarkHooks terminal_hooks() {
  BenchmarkHooks h;
  h.say = [](const std::string& text) {
    std::printf("elevsim benchmark: %s\n", text.c_str());
    std::fflush(stdout);
  };
  h.note = [](const std::string& note) { print_notes({note}); };
  h.preparation = progress_bars();
  h.cases = [](const std::string& stage) -> CasesDone {
    auto bar = std::make_shared<ProgressBar>(stage);
    return [bar, stage](size_t finished, size_t total) {
      bar->set_label(stage + " " + std::to_string(finished) + "/" + std::to_string(total));
      bar->update(static_cast<double>(finished) / total);
    };
  };
  return h;
}

int run(const BenchmarkArgs& a) {
  BenchmarkPlan plan = plan_benchmark(a.request);
  OutputFolder out(a.out, a.overwrite);
  run_benchmark(a.request, plan, terminal_hooks());
  const BenchmarkResults& r = plan.results;
  const nlohmann::json j = benchmark_json(r);
  const std::vector<std::string> figures = plot_benchmark(r, j, out);
  if (figures.empty() && r.controllers.size() > 1)
    std::fprintf(stderr, "elevsim: gnuplot not found: PNG figures skipped\n");
  write_file_atomically(out.staged("benchmark.json"), j.dump(2) + "\n");
  const std::string table = write_csv_table(a.format, out, "benchmark", benchmark_csv(r), benchmark_csv_unit);
  write_file_atomically(out.staged("report.md"), benchmark_markdown(j, figures, table));
  out.commit();
  print_benchmark_table(j);
  std::string written = "benchmark.json, " + table + ", report.md";
  for (const auto& f : figures) written += ", " + f;
  std::printf("wrote %s/{%s}\n", a.out.c_str(), written.c_str());
  return 0;
}

// the studies beside the nominal car's: perturbed plants, a commissioned
// population and its drift, an effort sweep, a load change
void add_study_options(CLI::App& sub, BenchmarkRequest& r) {
  sub.add_option("--mismatch", r.mismatch,
                 "plant mismatch: KEY=W,... relative half-widths W in [0, 1) of uniform factors on the car mass, "
                 "tilt inertia, shoe spring k1 (N/m) and damping c1 (N s/m), rail contact k2 (N/m) and c2 "
                 "(N s/m), actuator lag (s): keys mass, inertia, k1, k2, c1, c2, lag, e.g. "
                 "mass=0.3,inertia=0.3,k1=0.2,k2=0.3,c1=0.5,c2=0.5,lag=0.5; the designs keep the nominal plant; "
                 "needs --draws");
  sub.add_option("--draws", r.settings.draws,
                 "number of perturbed plants per load (the same for every controller, drawn from a fixed rule of "
                 "the draw and the load); default: none")
      ->check(whole_within(1, 10000));
  sub.add_option("--mismatch-seeds", r.mismatch_seeds,
                 "evaluation seeds of each perturbed plant, A or A-B within --seeds (default: the first of "
                 "--seeds)");
  sub.add_option("--population", r.population,
                 "a population of cars, each commissioned: KEY=W,... relative half-widths W in [0, 1) of the cars' "
                 "tolerances, keys as --mismatch, e.g. mass=0.15,inertia=0.15,k1=0.15,k2=0.2,c1=0.3,c2=0.3,lag=0.2; "
                 "each car identified through the sensors on its own seed, its drawing's masses, springs and "
                 "dampers fitted to that identification, and every identified-basis law designed on it, beside each "
                 "such law designed once on the nominal car (NAME@nominal); every law on every "
                 "car over --seeds; needs --cars; default --controllers: the benchmark's without the ablations");
  sub.add_option("--cars", r.cars, "number of cars of --population per load")->check(whole_within(1, kMaxCars));
  sub.add_option("--drift", r.drift,
                 "in-service drift of every car of --population after its commissioning, without a new "
                 "identification: KEY=F,... factors F > 0 on the keys of --mismatch, e.g. mass=1.5,inertia=1.5 "
                 "(the light car loaded to the heavy car's 3000 kg), k2=0.7,c2=0.7 (worn rollers), lag=1.2 (an "
                 "aged actuator)");
  sub.add_option("--effort-sweep", r.effort_sweep,
                 "equal effort: each law with an effort knob also runs with it scaled by N factors k from " +
                     number_text(kEffortScaleMin) + " to " + number_text(kEffortScaleMax) +
                     ", geometric (rows NAME@effort=K; LQR-based laws: the control weight r / k^2; im-smc, ga-smc: "
                     "the force weight mu / k^4, below k = 1 from at least 1e-3; skyhook: its gains x k), on the "
                     "nominal car and every seed; per law "
                     "the curve of the acceleration RMS reduction against the RMS force per shoe and the mean "
                     "actuator power, and its reduction at --matched-force; default: none")
      ->check(whole_within(2, kMaxEffortScales));
  sub.add_option("--matched-force", r.matched_force_n,
                 "the RMS force per shoe (N) at which --effort-sweep compares the laws, interpolated on each "
                 "seed's curve")
      ->check(positive("N"))
      ->capture_default_str();
  sub.add_option("--load-change", r.load_change_s,
                 "time (s) at which every run's car takes on the rated load (--load light: the heavy car's mass and "
                 "inertia) or loses it (heavy), every law keeping its design; per law the acceleration RMS "
                 "reduction after the change, over its first 2 s and in the steady state after it, and the time "
                 "(s) to come within 10 % of the same law run on the changed car from the start (every case runs "
                 "twice); in [--warmup, --duration - 3 s]")
      ->check(non_negative("s"));
}

// the car, the rail and the controllers: what every case of the study shares
void add_case_options(CLI::App& sub, BenchmarkArgs& a) {
  sub.add_option("--load", a.request.loads, "light, heavy or both")
      ->check(CLI::IsMember({"light", "heavy", "both"}))
      ->capture_default_str();
  sub.add_option("--mjcf", a.request.car.mjcf, "MJCF file of a car with the structure of models/car.xml");
  sub.add_option("--force-limit", a.request.car.load.force_limit_n, "force limit of each guide-shoe actuator (N)")
      ->check(positive("N"));
  sub.add_option("--rail", a.request.settings.rail.spec, kRailHelp)->capture_default_str();
  sub.add_option("--speed", a.request.settings.rail.speed_mps, "car speed along the rails (m/s, at most 30)")
      ->check(within(1e-3, kMaxCarSpeed_mps, "m/s"))
      ->capture_default_str();
  add_trip_option(sub, a.trip);
  add_control_options(sub, a.request.settings.control);
  sub.add_option("--controllers", a.request.controllers,
                 "comma-separated controllers (passive is always in); " + controller_help())
      ->capture_default_str();
}

// the seeds, the reference, the preparation and how the cases run
void add_run_options(CLI::App& sub, BenchmarkArgs& a) {
  sub.add_option("--seeds", a.request.seeds, "evaluation seeds A-B (rail and sensor noise), A < B")
      ->capture_default_str();
  sub.add_option("--reference", a.request.reference,
                 "the controller the paired differences are against: each controller's reduction minus its, "
                 "seed by seed (percentage points, > 0: the controller reduces more); one of --controllers "
                 "(default: " +
                     the_controller_where(&ControllerEntry::paper_method).name + ", the paper's law, when it runs)");
  sub.add_option("--preparation-seed", a.request.preparation_seed,
                 "seed of the preparation, once per load: GA-LQR trains on seed + 1000 and IM-SMC identifies on "
                 "seed + 2000; none of the three may be an evaluation seed")
      ->check(seed_value())
      ->capture_default_str();
  add_preparation_file_options(sub, a.request.settings.preparation, ", one load's model with --load light or heavy",
                               ", for every load");
  sub.add_option("--jobs", a.request.settings.jobs, "parallel cases (default: the number of hardware threads)")
      ->check(whole_within(1, 4096))
      ->capture_default_str();
  sub.add_option("--duration", a.request.settings.duration_s, "simulated time per case (s)")
      ->check(positive("s"))
      ->capture_default_str();
  sub.add_option("--warmup", a.request.settings.warmup_s, "start of each record left out of the indicators (s)")
      ->check(non_negative("s"))
      ->capture_default_str();
}

// what the flags imply once parsed: a population's laws, --matched-force's
// sweep, and --trip's rail, duration and warm-up as every command reads them
void complete_request(CLI::App& sub, BenchmarkArgs& a) {
  if (!a.request.population.empty() && sub.count("--controllers") == 0)
    a.request.controllers = population_controllers();
  if (sub.count("--matched-force") > 0 && a.request.effort_sweep == 0)
    throw InputError("--matched-force needs --effort-sweep N (the curves it interpolates on)");
  CaseDescription d;
  d.rail = a.request.settings.rail;
  d.duration_s = a.request.settings.duration_s;
  d.warmup_s = a.request.settings.warmup_s;
  apply_trip_option(sub, a.trip, d);
  a.request.settings.rail = d.rail;
  a.request.settings.duration_s = d.duration_s;
  a.request.settings.warmup_s = d.warmup_s;
}

}  // namespace

Command add_benchmark_command(CLI::App& app) {
  auto a = std::make_shared<BenchmarkArgs>();
  CLI::App* sub = app.add_subcommand(
      "benchmark",
      "every controller on the same evaluation seeds, light and heavy car; mean, std and 95 % CI over "
      "the seeds of each reduction against passive, and paired differences against a reference (--reference); writes "
      "DIR/benchmark.json, benchmark.csv, report.md and PNG figures");
  add_case_options(*sub, *a);
  add_run_options(*sub, *a);
  add_study_options(*sub, a->request);
  add_format_option(*sub, a->format, "the table of every case (benchmark.csv or benchmark.mat)");
  add_output_options(*sub, a->out, a->overwrite);
  return {sub, [a, sub] {
            complete_request(*sub, *a);
            return run(*a);
          }};
}

}  // namespace elevsim
