// elevsim sweep: a grid of cases (TOML) on every core, one table at the end.
// Rows go to DIR/journal.tsv as cases finish (a stopped sweep resumes with
// --resume); DIR/results.csv is written in case order when all are done.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "analysis/atomic_output.h"
#include "apps/commands.h"
#include "apps/flag_checks.h"
#include "apps/progress_bar.h"
#include "apps/sweep_mpi.h"
#include "apps/table_output.h"
#include "cases/sweep/sweep_figure.h"
#include "cases/sweep/sweep_results.h"
#include "cases/sweep/sweep_runner.h"
#include "cases/sweep/sweep_spec.h"
#include "common/input_error.h"
#include "controllers/controller_registry.h"

namespace elevsim {

namespace {

struct SweepArgs {
  std::string file;
  std::string out = "elevsim-sweep";
  bool overwrite = false;  // --overwrite: replace a results folder that --out names (not with --resume)
  int jobs = 0;
  bool dry_run = false, resume = false, keep_timeseries = false;
  std::string plot;
  std::string shard;
  std::string format = "csv";  // --format: results.csv or results.mat
};

struct MergeArgs {
  std::string file;
  std::vector<std::string> dirs;
  std::string out = "elevsim-sweep";
  bool overwrite = false;
  std::string format = "csv";
};

// sweep-merge: the shards' journals joined into the table an unsharded run writes
int merge(const MergeArgs& a) {
  const SweepSpec spec = read_sweep(a.file);
  const std::map<long, std::string> done = merged_journals(spec, a.file, a.dirs);
  OutputFolder out(a.out, a.overwrite);
  std::string written;
  const long failed = write_results(out.staged("results.csv").parent_path(), done, a.format, &written);
  out.commit();
  std::printf("wrote %s/%s: %zu cases from %zu shards, %ld failed\n", a.out.c_str(), written.c_str(), done.size(),
              a.dirs.size(), failed);
  return exit_status(failed);
}

// --shard I/N: the cases whose id % N == I
std::pair<long, long> parse_shard(const std::string& s) {
  long i = -1, n = 0;
  char slash = 0, extra = 0;
  std::istringstream in(s);
  if (s.empty()) return {0, 1};
  if (!(in >> i >> slash >> n) || slash != '/' || (in >> extra) || n < 1 || i < 0 || i >= n)
    throw InputError("--shard " + s + ": I/N with 0 <= I < N, e.g. 0/4");
  return {i, n};
}

// --dry-run: the cases and their parameters
void print_cases(const SweepSpec& spec) {
  std::printf("%zu cases (indicators from %g s)\n", spec.cases.size(), spec.warmup_s);
  for (const auto& n : sweep_parameter_columns()) std::printf("%s ", n.c_str());
  std::printf("\n");
  for (const auto& c : spec.cases) {
    for (const auto& v : c.parameters) std::printf("%s ", v.c_str());
    std::printf("\n");
  }
}

// the shard this process runs: --shard, or under mpirun its rank of the world
std::pair<long, long> this_shard(const SweepArgs& a, std::pair<long, long> shard, const MpiWorld& world) {
  if (world.size == 1) return shard;
  if (!a.shard.empty()) throw InputError("--shard: under mpirun the ranks are the shards");
  if (a.resume) throw InputError("--resume: not under mpirun (resume with one process)");
  return {world.rank, world.size};
}

// the preparations' bars (the simulations unreported), and `bar` counting the cases and the failed ones
SweepHooks sweep_hooks(ProgressBar& bar) {
  SweepHooks hooks;
  hooks.each_case = progress_bar_hooks();
  hooks.case_done = [&bar](size_t finished, size_t failed, size_t total) {
    bar.set_label("cases " + std::to_string(finished) + "/" + std::to_string(total) + ", " + std::to_string(failed) +
                  " failed");
    bar.update(static_cast<double>(finished) / total);
  };
  return hooks;
}

int run(const SweepArgs& a) {
  const SweepSpec spec = read_sweep(a.file);
  if (a.dry_run) {
    print_cases(spec);
    return 0;
  }
  const SweepPlot plot = parse_sweep_plot(a.plot);
  const std::pair<long, long> shard = parse_shard(a.shard);  // refused before MPI starts
  const MpiWorld world = mpi_start();
  struct Finish {  // MPI_Finalize on every way out
    const MpiWorld& w;
    ~Finish() { mpi_finish(w); }
  } finish{world};
  const auto [shard_i, shard_n] = this_shard(a, shard, world);
  const std::filesystem::path dir = checked_output_path(a.out, "out"), journal = dir / "journal.tsv";
  std::map<long, std::string> done = open_sweep_folder({a.out, a.resume, a.overwrite, world.rank == 0}, spec, dir);

  const SweepModels models = load_sweep_models(spec);
  std::vector<const SweepCase*> todo;
  for (const auto& c : spec.cases)
    if (c.id % shard_n == shard_i && !done.count(c.id)) todo.push_back(&c);
  // the cases with a preparation (an identification, a GA tuning) first, the
  // longest work before the short cases that fill the cores at the end; the
  // table is in case order whatever order they finish in
  std::stable_partition(todo.begin(), todo.end(), [](const SweepCase* c) { return case_has_preparation(*c); });
  const int jobs = a.jobs > 0 ? a.jobs : std::max(1u, std::thread::hardware_concurrency());
  if (world.rank == 0)
    std::printf("elevsim sweep: %zu cases (%zu done before), %d jobs%s\n", spec.cases.size(), done.size(), jobs,
                world.size > 1 ? (" on each of " + std::to_string(world.size) + " MPI ranks").c_str() : "");

  std::ofstream log;  // rank 0 keeps the journal
  if (world.rank == 0) {
    drop_cut_line(journal);
    log.open(journal, std::ios::app);
  }
  {
    ProgressBar bar("cases");
    run_sweep_cases(todo, models, jobs, a.keep_timeseries ? dir / "cases" : std::filesystem::path(),
                    world.rank == 0 ? &log : nullptr, done, sweep_hooks(bar));
  }
  // MPI: rank 0 takes every rank's rows into its journal and the table
  if (world.size > 1) {
    const std::map<long, std::string> all = mpi_gather_rows(world, done);
    if (world.rank != 0) return 0;
    for (const auto& [id, row] : all)
      if (!done.count(id)) log << id << '\t' << row << '\n';
    done = all;
  }
  log.close();

  std::string written;
  const long failed = write_results(dir, done, a.format, &written);
  if (!plot.y.empty()) plot_results(plot, done, dir);
  std::printf("wrote %s/%s: %zu cases, %ld failed\n", a.out.c_str(), written.c_str(), done.size(), failed);
  return exit_status(failed);
}

}  // namespace

Command add_sweep_command(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* sub = app.add_subcommand("sweep",
                                     "a grid of cases from a TOML file on every core; DIR/results.csv has one "
                                     "row per case (parameters and indicators); exit status 100 + failures "
                                     "when cases fail");
  sub->add_option("file", a->file, "sweep file (TOML, see models/sweeps/smoke.toml)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--out", a->out, "output folder")->capture_default_str();
  sub->add_option("--jobs", a->jobs, "parallel cases (default: the number of cores)")->check(non_negative(""));
  sub->add_flag("--overwrite", a->overwrite, "replace --out if it holds an earlier sweep (not with --resume)");
  sub->add_flag("--dry-run", a->dry_run, "print the cases and stop");
  sub->add_flag("--keep-timeseries", a->keep_timeseries, "also write DIR/cases/<case>/timeseries.csv and metrics.json");
  sub->add_flag("--resume", a->resume, "finish a stopped sweep in --out (computes only the missing cases)");
  sub->add_option("--shard", a->shard,
                  "I/N: run only the cases whose number modulo N is I (0 <= I < N); join "
                  "the shards with elevsim sweep-merge");
  sub->add_option("--plot", a->plot,
                  "INDICATOR:PARAMETER, a PNG of a results.csv column against a parameter, "
                  "e.g. acceleration_rms_m_s2:speed_mps");
  add_format_option(*sub, a->format, "the table of every case (results.csv or results.mat, written when all are done)");
  return {sub, [a] { return run(*a); }};
}

Command add_sweep_merge_command(CLI::App& app) {
  auto a = std::make_shared<MergeArgs>();
  CLI::App* sub = app.add_subcommand("sweep-merge",
                                     "join the folders of a sharded sweep (--shard I/N) into the "
                                     "results.csv an unsharded run writes");
  sub->add_option("file", a->file, "the sweep file the shards ran")->required()->check(CLI::ExistingFile);
  sub->add_option("dirs", a->dirs, "the shards' output folders")->required();
  sub->add_option("--out", a->out, "output folder")->capture_default_str();
  sub->add_flag("--overwrite", a->overwrite, "replace --out if it holds earlier results");
  add_format_option(*sub, a->format, "the joined table (results.csv or results.mat)");
  return {sub, [a] { return merge(*a); }};
}

}  // namespace elevsim
