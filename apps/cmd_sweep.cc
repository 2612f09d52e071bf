// elevsim sweep: a grid of cases (TOML) on every core, one table at the end.
// Rows go to DIR/journal.tsv as cases finish (a stopped sweep resumes with
// --resume); DIR/results.csv is written in case order when all are done.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "analysis/atomic_output.h"
#include "analysis/gnuplot.h"
#include "analysis/input_error.h"
#include "analysis/vibration_metrics.h"
#include "apps/commands.h"
#include "apps/flag_checks.h"
#include "apps/common_options.h"
#include "apps/progress_bar.h"
#include "apps/sweep_mpi.h"
#include "apps/sweep_spec.h"
#include "cases/case_pipeline.h"

namespace elevsim {

namespace {

struct SweepArgs {
  std::string file;
  std::string out = "elevsim-sweep";
  int jobs = 0;
  bool dry_run = false, resume = false, keep_timeseries = false;
  std::string plot;
  std::string shard;
};

// the fields of a results row (quotes respected, removed)
std::vector<std::string> split_row(const std::string& row) {
  std::vector<std::string> f;
  std::string cur;
  bool quoted = false;
  for (char ch : row) {
    if (ch == '"') quoted = !quoted;
    else if (ch == ',' && !quoted) f.push_back(cur), cur.clear();
    else cur += ch;
  }
  f.push_back(cur);
  return f;
}

bool row_failed(const std::string& row) {
  const auto f = split_row(row);
  return f.size() >= 2 && f[f.size() - 2] == "failed";  // the status column, before the error
}

// 0 when every case passed, else 100 + the number failed (at most 200)
int exit_status(long failed) { return failed == 0 ? 0 : 100 + static_cast<int>(std::min<long>(failed, 100)); }

long write_results(const std::filesystem::path& dir, const std::map<long, std::string>& done);
std::map<long, std::string> read_journal(const std::filesystem::path& p);

struct MergeArgs {
  std::string file;
  std::vector<std::string> dirs;
  std::string out = "elevsim-sweep";
};

// sweep-merge: the shards' journals joined into the table an unsharded run writes
int merge(const MergeArgs& a) {
  const SweepSpec spec = read_sweep(a.file);
  std::map<long, std::string> done;
  for (const auto& d : a.dirs) {
    const std::filesystem::path j = std::filesystem::path(d) / "journal.tsv";
    if (!std::filesystem::exists(j)) throw InputError(d + ": no journal.tsv (not a sweep folder)");
    for (const auto& [id, row] : read_journal(j)) {
      const auto it = done.find(id);
      if (it != done.end() && it->second != row)
        throw InputError(d + ": case " + std::to_string(id) + " differs from another shard's");
      done[id] = row;
    }
  }
  std::vector<long> missing;
  for (const auto& c : spec.cases)
    if (!done.count(c.id)) missing.push_back(c.id);
  if (!missing.empty())
    throw InputError(std::to_string(missing.size()) + " of " + std::to_string(spec.cases.size()) +
                     " cases are in no shard (first: case " + std::to_string(missing.front()) + ")");
  if (done.size() != spec.cases.size()) throw InputError("the shards hold cases that " + a.file + " does not name");
  std::filesystem::create_directories(a.out);
  const long failed = write_results(a.out, done);
  std::printf("wrote %s/results.csv: %zu cases from %zu shards, %ld failed\n", a.out.c_str(), done.size(),
              a.dirs.size(), failed);
  return exit_status(failed);
}

// indicator columns of results.csv, after the parameters (SI units in the names)
const std::vector<std::string>& indicator_columns() {
  static const std::vector<std::string> c = [] {
    std::vector<std::string> v;
    // indicator, unit of max and rms, unit of the PSD peak fp
    const char* ind[][3] = {{"acceleration", "m_s2", "m2_s4_per_hz"}, {"displacement", "m", "m2_per_hz"},
                            {"angle", "rad", "rad2_per_hz"}, {"angular_acceleration", "rad_s2", "rad2_s4_per_hz"},
                            {"floor_acceleration", "m_s2", "m2_s4_per_hz"}};
    for (const auto& i : ind) {
      v.push_back(std::string(i[0]) + "_max_" + i[1]);
      v.push_back(std::string(i[0]) + "_rms_" + i[1]);
      v.push_back(std::string(i[0]) + "_fp_" + i[2]);
    }
    for (const char* k : {"floor_max_pk_pk_m_s2", "floor_a95_pk_pk_m_s2", "floor_wd_rms_m_s2", "force_max_n",
                          "force_rms_n", "power_w", "status", "error"})
      v.push_back(k);
    return v;
  }();
  return c;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return q + "\"";
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.8g", v);
  return b;
}

struct Models {
  std::map<std::string, std::unique_ptr<EngineModel>> by_key;  // one shared mjModel per variant
  static std::string key(const SweepCase& c) { return c.load + "/" + num(c.mass_kg) + "/" + num(c.force_limit_n); }
};

// one case of the grid as its results row (a failed case: its error)
std::string sweep_row(const SweepCase& c, const SweepSpec& spec, const EngineModel& engine,
                      const std::filesystem::path& keep_dir) {
  std::vector<std::string> out;
  try {
    CaseDescription d;
    d.controller = c.controller;
    d.rail.spec = c.rail;
    d.rail.seed = c.seed;
    d.rail.speed_mps = c.speed_mps;
    d.control.noise = c.noise;
    d.control.noise_scale = c.noise_scale;
    d.control.actuator_lag_s = c.actuator_lag_s;
    d.control.adapt = c.adapt;
    d.control.experiment = c.experiment;
    d.control.design_model = c.design_model;
    d.duration_s = c.duration_s;
    d.warmup_s = spec.warmup_s;
    const CaseResult r = run_case(engine, d, progress_bar_hooks());  // the preparation's bars; the simulations unreported
    const nlohmann::json &m = r.indicators, &act = r.actuator;
    if (!keep_dir.empty()) {  // --keep-timeseries: the case's own files
      const std::filesystem::path dir = keep_dir / std::to_string(c.id);
      std::filesystem::create_directories(dir);
      write_file_atomically(dir / "timeseries.csv", to_csv(r.timeseries));
      nlohmann::json mm = m;
      mm.update(act);
      write_file_atomically(dir / "metrics.json", mm.dump(2) + "\n");
    }
    for (const char* k : {"acceleration", "displacement", "angle", "angular_acceleration", "floor_acceleration"})
      for (const char* s : {"max", "rms", "fp"}) out.push_back(num(m[k][s].get<double>()));
    const auto& f = m["ride_quality"]["floor"];
    out.push_back(num(f["max_pk_pk"].get<double>()));
    out.push_back(num(f["a95_pk_pk"].get<double>()));
    out.push_back(num(f["wd_rms"].get<double>()));
    out.push_back(num(act["force"]["max"].get<double>()));
    out.push_back(num(act["force"]["rms"].get<double>()));
    out.push_back(num(act["power_w"].get<double>()));
    out.push_back("ok");
    out.push_back("");
  } catch (const std::exception& e) {
    out.assign(indicator_columns().size() - 2, "");
    out.push_back("failed");
    out.push_back(e.what());
  }
  std::string row;
  for (const auto& v : sweep_parameter_values(c)) row += csv_field(v) + ",";
  for (size_t i = 0; i < out.size(); ++i) row += csv_field(out[i]) + (i + 1 < out.size() ? "," : "");
  return row;
}


std::map<long, std::string> read_journal(const std::filesystem::path& p) {
  const size_t fields = sweep_parameter_columns().size() + indicator_columns().size();
  std::map<long, std::string> done;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    // a last line without its '\n' was cut by a kill (a failed row cut in its
    // message still has every field): its case is computed again
    if (in.eof()) break;
    const auto tab = line.find('\t');
    if (tab == std::string::npos || split_row(line.substr(tab + 1)).size() != fields) continue;
    try {
      done[std::stol(line.substr(0, tab))] = line.substr(tab + 1);
    } catch (const std::exception&) {
    }
  }
  return done;
}

// the table, in case order; returns the number of failed cases
long write_results(const std::filesystem::path& dir, const std::map<long, std::string>& done) {
  std::string csv;
  for (const auto& n : sweep_parameter_columns()) csv += n + ",";
  const auto& ic = indicator_columns();
  for (size_t i = 0; i < ic.size(); ++i) csv += ic[i] + (i + 1 < ic.size() ? "," : "\n");
  long failed = 0;
  for (const auto& [id, row] : done) {
    csv += row + "\n";
    if (row_failed(row)) ++failed;
  }
  write_file_atomically(dir / "results.csv", csv);
  return failed;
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

int run(const SweepArgs& a) {
  const SweepSpec spec = read_sweep(a.file);
  if (a.dry_run) {
    std::printf("%zu cases (indicators from %g s)\n", spec.cases.size(), spec.warmup_s);
    for (const auto& n : sweep_parameter_columns()) std::printf("%s ", n.c_str());
    std::printf("\n");
    for (const auto& c : spec.cases) {
      for (const auto& v : sweep_parameter_values(c)) std::printf("%s ", v.c_str());
      std::printf("\n");
    }
    return 0;
  }
  std::string plot_y, plot_x;
  if (!a.plot.empty()) {
    const auto colon = a.plot.find(':');
    if (colon == std::string::npos) throw InputError("--plot: INDICATOR:PARAMETER, e.g. acceleration_rms_m_s2:speed_mps");
    plot_y = a.plot.substr(0, colon);
    plot_x = a.plot.substr(colon + 1);
    const auto& ic = indicator_columns();
    const auto& pc = sweep_parameter_columns();
    if (std::find(ic.begin(), ic.end(), plot_y) == ic.end())
      throw InputError("--plot: '" + plot_y + "' is not an indicator column of results.csv");
    if (std::find(pc.begin(), pc.end(), plot_x) == pc.end())
      throw InputError("--plot: '" + plot_x + "' is not a parameter column of results.csv");
  }
  auto [shard_i, shard_n] = parse_shard(a.shard);
  const MpiWorld world = mpi_start();
  struct Finish {  // MPI_Finalize on every way out
    const MpiWorld& w;
    ~Finish() { mpi_finish(w); }
  } finish{world};
  if (world.size > 1) {
    if (!a.shard.empty()) throw InputError("--shard: under mpirun the ranks are the shards");
    if (a.resume) throw InputError("--resume: not under mpirun (resume with one process)");
    shard_i = world.rank;
    shard_n = world.size;
  }
  const std::filesystem::path dir(a.out), journal = dir / "journal.tsv";
  if (std::filesystem::exists(journal) && !a.resume)
    throw InputError("--out " + a.out + " holds a sweep already (journal.tsv): --resume to finish it, or another --out");
  std::filesystem::create_directories(dir);
  std::map<long, std::string> done = a.resume ? read_journal(journal) : std::map<long, std::string>{};

  Models models;
  for (const auto& c : spec.cases) {
    auto& slot = models.by_key[Models::key(c)];
    if (!slot) {
      CarOptions car;
      car.load.load = c.load;
      car.load.mass_kg = c.mass_kg;
      car.load.force_limit_n = c.force_limit_n;
      slot = std::make_unique<EngineModel>(load_engine(car));
    }
  }
  std::vector<const SweepCase*> todo;
  for (const auto& c : spec.cases)
    if (c.id % shard_n == shard_i && !done.count(c.id)) todo.push_back(&c);
  const int jobs = a.jobs > 0 ? a.jobs : std::max(1u, std::thread::hardware_concurrency());
  if (world.rank == 0)
    std::printf("elevsim sweep: %zu cases (%zu done before), %d jobs%s\n", spec.cases.size(), done.size(), jobs,
                world.size > 1 ? (" on each of " + std::to_string(world.size) + " MPI ranks").c_str() : "");

  // a line cut by a kill is dropped from the journal (not ended with a '\n',
  // which would make it a whole row for a later --resume)
  if (world.rank == 0 && std::filesystem::exists(journal)) {
    std::ifstream in(journal, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    const size_t end = text.rfind('\n');
    in.close();
    if (text.size() != (end == std::string::npos ? 0 : end + 1))
      std::filesystem::resize_file(journal, end == std::string::npos ? 0 : end + 1);
  }
  std::ofstream log;
  if (world.rank == 0) log.open(journal, std::ios::app);
  std::mutex mutex;
  std::atomic<size_t> next{0};
  size_t finished = 0, failed_so_far = 0;
  ProgressBar bar("cases");
  auto worker = [&] {
    for (size_t i = next++; i < todo.size(); i = next++) {
      const SweepCase& c = *todo[i];
      const std::string row =
          sweep_row(c, spec, *models.by_key[Models::key(c)], a.keep_timeseries ? dir / "cases" : std::filesystem::path());
      std::lock_guard lock(mutex);
      if (world.rank == 0) {
        log << c.id << '\t' << row << '\n';
        log.flush();
      }
      done[c.id] = row;
      ++finished;
      if (row_failed(row)) ++failed_so_far;
      bar.set_label("cases " + std::to_string(finished) + "/" + std::to_string(todo.size()) + ", " +
                    std::to_string(failed_so_far) + " failed");
      bar.update(static_cast<double>(finished) / todo.size());
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::min<int>(jobs, std::max<size_t>(1, todo.size())); ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  // MPI: rank 0 takes every rank's rows into its journal and the table
  if (world.size > 1) {
    const std::map<long, std::string> all = mpi_gather_rows(world, done);
    if (world.rank != 0) return 0;
    for (const auto& [id, row] : all)
      if (!done.count(id)) log << id << '\t' << row << '\n';
    done = all;
  }
  log.close();

  const long failed = write_results(dir, done);
  const auto& ic = indicator_columns();
  if (!plot_y.empty()) {
    // one series per controller: indicator against the parameter
    const auto& pc = sweep_parameter_columns();
    const size_t xi = std::find(pc.begin(), pc.end(), plot_x) - pc.begin();
    const size_t yi = pc.size() + (std::find(ic.begin(), ic.end(), plot_y) - ic.begin());
    const size_t ci = std::find(pc.begin(), pc.end(), "controller") - pc.begin();
    std::map<std::string, Series> by_controller;
    for (const auto& [id, row] : done) {
      const std::vector<std::string> f = split_row(row);
      if (f.size() <= yi || f[yi].empty()) continue;
      Series& s = by_controller[f[ci]];
      s.title = f[ci];
      s.style = "points";
      try {
        s.x.push_back(std::stod(f[xi]));
      } catch (...) {
        s.x.push_back(static_cast<double>(id));  // a text parameter: by case
      }
      s.y.push_back(std::stod(f[yi]));
    }
    Panel p{plot_y + " against " + plot_x, plot_x, plot_y, false, false, std::nullopt, {}};
    for (auto& [k, s] : by_controller) p.series.push_back(s);
    OutputFolder figs(dir / "figures");
    if (plot_png({p}, figs.staged(plot_y + "_vs_" + plot_x + ".png")))
      figs.commit();
  }
  std::printf("wrote %s/results.csv: %zu cases, %ld failed\n", a.out.c_str(), done.size(), failed);
  return exit_status(failed);
}

}  // namespace

Command add_sweep_command(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* sub = app.add_subcommand("sweep", "a grid of cases from a TOML file on every core; DIR/results.csv has one "
                                              "row per case (parameters and indicators); exit status 100 + failures "
                                              "when cases fail");
  sub->add_option("file", a->file, "sweep file (TOML, see models/sweeps/smoke.toml)")->required()->check(CLI::ExistingFile);
  sub->add_option("--out", a->out, "output folder")->capture_default_str();
  sub->add_option("--jobs", a->jobs, "parallel cases (default: the number of cores)")->check(non_negative(""));
  sub->add_flag("--dry-run", a->dry_run, "print the cases and stop");
  sub->add_flag("--keep-timeseries", a->keep_timeseries, "also write DIR/cases/<case>/timeseries.csv and metrics.json");
  sub->add_flag("--resume", a->resume, "finish a stopped sweep in --out (computes only the missing cases)");
  sub->add_option("--shard", a->shard, "I/N: run only the cases whose number modulo N is I (0 <= I < N); join "
                                       "the shards with elevsim sweep-merge");
  sub->add_option("--plot", a->plot, "INDICATOR:PARAMETER, a PNG of a results.csv column against a parameter, "
                                     "e.g. acceleration_rms_m_s2:speed_mps");
  return {sub, [a] { return run(*a); }};
}

Command add_sweep_merge_command(CLI::App& app) {
  auto a = std::make_shared<MergeArgs>();
  CLI::App* sub = app.add_subcommand("sweep-merge", "join the folders of a sharded sweep (--shard I/N) into the "
                                                    "results.csv an unsharded run writes");
  sub->add_option("file", a->file, "the sweep file the shards ran")->required()->check(CLI::ExistingFile);
  sub->add_option("dirs", a->dirs, "the shards' output folders")->required();
  sub->add_option("--out", a->out, "output folder")->capture_default_str();
  return {sub, [a] { return merge(*a); }};
}

}  // namespace elevsim
