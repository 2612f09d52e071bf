// Crash-safe sweeps: a sweep killed with SIGKILL and finished with --resume
// writes the table an uninterrupted run writes, byte for byte; a journal whose
// last line was cut is read without it; a case the engine cannot integrate is a
// failed row naming its cause, and the sweep goes on.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "tests/cli_process.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;

using elevsim::cli::Result;
using elevsim::cli::run;
using elevsim::cli::scratch;
using elevsim::cli::scratch_root;

std::string slurp(const fs::path& p) { return elevsim::cli::read_file(p); }

fs::path write_spec(const std::string& name, const std::string& text) {
  const fs::path f = scratch(name + ".toml");
  std::ofstream(f) << text;
  return f;
}

// the journal's complete lines (each ended by '\n')
std::vector<std::string> journal_lines(const fs::path& dir) {
  const std::string j = slurp(dir / "journal.tsv");
  std::vector<std::string> lines;
  for (size_t b = 0, e; (e = j.find('\n', b)) != std::string::npos; b = e + 1) lines.push_back(j.substr(b, e - b));
  return lines;
}

// the fields of a results.csv row (quotes respected, removed)
std::vector<std::string> fields(const std::string& row) {
  std::vector<std::string> f(1);
  bool quoted = false;
  for (char c : row) {
    if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
      f.emplace_back();
    else
      f.back() += c;
  }
  return f;
}

// results.csv as rows of named fields
std::vector<std::vector<std::string>> table_rows(const std::string& csv, std::vector<std::string>& header) {
  std::vector<std::vector<std::string>> rows;
  size_t b = 0, e = csv.find('\n');
  header = fields(csv.substr(0, e));
  for (b = e + 1; (e = csv.find('\n', b)) != std::string::npos; b = e + 1) rows.push_back(fields(csv.substr(b, e - b)));
  return rows;
}

size_t column(const std::vector<std::string>& header, const std::string& name) {
  return std::find(header.begin(), header.end(), name) - header.begin();
}

// 8 short cases, the passive car and LQG on four rail seeds (about a second
// each on a loaded core)
const char* kSmallSweep =
    "[sweep]\nduration_s = 3\nwarmup_s = 1\n[grid]\nseed = [1, 2, 3, 4]\ncontroller = [\"passive\", \"lqg\"]\n";
constexpr size_t kSmallCases = 8;

// the uninterrupted run of kSmallSweep, one job, done once for the tests below
const std::string& reference_table() {
  static const std::string table = [] {
    const fs::path spec = write_spec("small", kSmallSweep), dir = scratch("reference");
    const Result r = run("sweep " + spec.string() + " --jobs 1 --out " + dir.string());
    EXPECT_EQ(r.status, 0) << r.output;
    return slurp(dir / "results.csv");
  }();
  return table;
}

const fs::path& reference_dir() {
  reference_table();
  static const fs::path d = scratch_root() / "reference";
  return d;
}

// the sweep started as a child process, its output thrown away
pid_t spawn_sweep(const fs::path& spec, const fs::path& dir, int jobs) {
  const std::string bin = ELEVSIM_BIN, s = spec.string(), d = dir.string(), j = std::to_string(jobs);
  std::vector<char*> argv = {const_cast<char*>(bin.c_str()), const_cast<char*>("sweep"),
                             const_cast<char*>(s.c_str()),   const_cast<char*>("--jobs"),
                             const_cast<char*>(j.c_str()),   const_cast<char*>("--out"),
                             const_cast<char*>(d.c_str()),   nullptr};
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, bin.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

// runs the sweep in dir and SIGKILLs it once its journal holds at least one
// case and not all; false when it finished (or died) before it could be caught
bool kill_midway(const fs::path& spec, const fs::path& dir, size_t cases, int jobs) {
  const pid_t pid = spawn_sweep(spec, dir, jobs);
  EXPECT_GT(pid, 0);
  if (pid <= 0) return false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  int st = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    const size_t n = journal_lines(dir).size();
    if (n >= 1 && n < cases) {
      kill(pid, SIGKILL);
      waitpid(pid, &st, 0);
      return WIFSIGNALED(st) && WTERMSIG(st) == SIGKILL;  // not exited on its own just before
    }
    if (waitpid(pid, &st, WNOHANG) == pid) return false;  // done before we saw it midway
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &st, 0);
  ADD_FAILURE() << "the sweep wrote no journal line in 60 s";
  return false;
}

TEST(SweepResume, KilledMidwayAndResumedGivesTheUninterruptedTableByteForByte) {
  const std::string& table = reference_table();
  ASSERT_EQ(std::count(table.begin(), table.end(), '\n'), static_cast<long>(kSmallCases) + 1);  // header + cases
  const fs::path spec = write_spec("small", kSmallSweep), dir = scratch("killed");
  bool killed = false;
  for (int attempt = 0; attempt < 3 && !killed; ++attempt) {  // a run too quick to catch is tried again
    fs::remove_all(dir);
    killed = kill_midway(spec, dir, kSmallCases, 2);
  }
  ASSERT_TRUE(killed) << "the sweep could not be caught midway";
  // it really stopped midway: some rows journaled, not all, no table
  const size_t before = journal_lines(dir).size();
  EXPECT_GE(before, 1u);
  EXPECT_LT(before, kSmallCases);
  EXPECT_FALSE(fs::exists(dir / "results.csv"));
  // a stopped sweep is not started over by mistake
  const Result again = run("sweep " + spec.string() + " --jobs 2 --out " + dir.string());
  EXPECT_EQ(again.status, 2) << again.output;
  EXPECT_NE(again.output.find("--resume"), std::string::npos) << again.output;
  const Result r = run("sweep " + spec.string() + " --jobs 2 --resume --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("(" + std::to_string(before) + " done before)"), std::string::npos) << r.output;
  EXPECT_EQ(slurp(dir / "results.csv"), table);
  EXPECT_EQ(journal_lines(dir).size(), kSmallCases);  // every case once: none computed twice
}

TEST(SweepResume, AJournalCutMidLineIsReadWithoutTheCutLine) {
  const std::string& table = reference_table();
  const std::vector<std::string> lines = journal_lines(reference_dir());
  ASSERT_EQ(lines.size(), kSmallCases);
  const std::set<std::string> whole(lines.begin(), lines.end());
  const fs::path spec = write_spec("small", kSmallSweep), dir = scratch("cut");
  // the last case's row cut in the case number, after the tab, in a number,
  // just before the last field
  const std::string& last = lines.back();
  const size_t kept = lines.size() - 1;
  const std::vector<size_t> cuts = {1, last.find('\t') + 1, last.size() / 2, last.rfind(',')};
  for (size_t cut : cuts) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    {
      std::ofstream out(dir / "journal.tsv", std::ios::binary);
      for (size_t i = 0; i < kept; ++i) out << lines[i] << "\n";
      out << last.substr(0, cut);  // the last write, cut by the kill
    }
    const Result r = run("sweep " + spec.string() + " --jobs 2 --resume --out " + dir.string());
    ASSERT_EQ(r.status, 0) << "cut at " << cut << "\n" << r.output;
    EXPECT_NE(r.output.find("(" + std::to_string(kept) + " done before)"), std::string::npos)
        << "cut at " << cut << "\n"
        << r.output;
    EXPECT_EQ(slurp(dir / "results.csv"), table) << "cut at " << cut;
    // the cut piece is gone: the journal holds whole rows only, so a later kill
    // and resume read it the same way
    const std::vector<std::string> after = journal_lines(dir);
    EXPECT_EQ(after.size(), kSmallCases) << "cut at " << cut;
    for (const auto& l : after) EXPECT_TRUE(whole.count(l)) << "cut at " << cut << ": " << l;
    EXPECT_EQ(slurp(dir / "journal.tsv").back(), '\n');
  }
}

TEST(SweepResume, AFailedRowCutInItsMessageIsComputedAgain) {
  // a failed row ends with its message: a cut there leaves every field in place
  // the second car too light for the timestep: its case fails when it runs
  const fs::path spec =
                     write_spec("failing", "[sweep]\nduration_s = 2\nwarmup_s = 1\n[grid]\nmass_kg = [2000.0, 1e-9]\n"),
                 ref = scratch("failing_ref"), dir = scratch("failing_cut");
  const Result r0 = run("sweep " + spec.string() + " --jobs 1 --out " + ref.string());
  ASSERT_EQ(r0.status, 101) << r0.output;
  const std::vector<std::string> lines = journal_lines(ref);
  ASSERT_EQ(lines.size(), 2u);
  const auto failed = std::find_if(lines.begin(), lines.end(),
                                   [](const std::string& l) { return l.find(",failed,") != std::string::npos; });
  ASSERT_NE(failed, lines.end());
  const auto ok = failed == lines.begin() ? lines.begin() + 1 : lines.begin();
  fs::create_directories(dir);
  {
    std::ofstream out(dir / "journal.tsv", std::ios::binary);
    out << *ok << "\n" << failed->substr(0, failed->size() - 4);  // the message's last characters lost
  }
  const Result r = run("sweep " + spec.string() + " --jobs 1 --resume --out " + dir.string());
  EXPECT_EQ(r.status, 101) << r.output;
  EXPECT_NE(r.output.find("(1 done before)"), std::string::npos) << r.output;
  EXPECT_EQ(slurp(dir / "results.csv"), slurp(ref / "results.csv"));
}

TEST(SweepDivergence, ACarTheIntegratorCannotHoldFailsWithItsCauseAndTheSweepGoesOn) {
  // 1e-9 kg: the car's stiffest mode far beyond what the timestep can hold
  const fs::path spec = write_spec("diverging",
                                   "[sweep]\nduration_s = 2\nwarmup_s = 1\n[grid]\nmass_kg = [1e-9, 2000.0]\n"),
                 dir = scratch("diverging");
  const Result r = run("sweep " + spec.string() + " --jobs 2 --out " + dir.string());
  EXPECT_EQ(r.status, 101) << r.output;  // 100 + one failed case
  std::vector<std::string> header;
  const auto rows = table_rows(slurp(dir / "results.csv"), header);
  ASSERT_EQ(rows.size(), 2u);
  const size_t mass = column(header, "mass_kg"), status = column(header, "status"), error = column(header, "error"),
               acc = column(header, "acceleration_rms_m_s2");
  ASSERT_LT(std::max({mass, status, error, acc}), header.size());
  for (const auto& row : rows) ASSERT_EQ(row.size(), header.size());
  EXPECT_EQ(std::stod(rows[0][mass]), 1e-9);
  EXPECT_EQ(rows[0][status], "failed");
  const std::string& cause = rows[0][error];
  EXPECT_TRUE(cause.find("timestep") != std::string::npos || cause.find("diverge") != std::string::npos) << cause;
  EXPECT_EQ(rows[0][acc], "");  // no indicators from a run that did not happen
  EXPECT_EQ(std::stod(rows[1][mass]), 2000.0);
  EXPECT_EQ(rows[1][status], "ok");
  EXPECT_EQ(rows[1][error], "");
  EXPECT_GT(std::stod(rows[1][acc]), 0.0);
}

TEST(SweepResume, AResumeOfAChangedSweepIsRefusedNamingWhatChanged) {
  const fs::path spec = write_spec("small", kSmallSweep), dir = scratch("changed");
  ASSERT_EQ(run("sweep " + spec.string() + " --jobs 2 --out " + dir.string()).status, 0);
  const std::string table = slurp(dir / "results.csv");
  // other seeds, fewer cases, another warm-up: each refused with exit 2, nothing computed or written
  std::string other = kSmallSweep;
  const size_t seed = other.find("seed = [");
  ASSERT_NE(seed, std::string::npos);
  other.replace(seed, 8, "seed = [7, ");
  const fs::path changed = write_spec("small_changed", other);
  const Result r = run("sweep " + changed.string() + " --jobs 2 --resume --out " + dir.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--resume"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("resume only the sweep it began"), std::string::npos) << r.output;
  EXPECT_EQ(slurp(dir / "results.csv"), table);
  // a journal row that is not its case's (written by hand, no cases.tsv) is refused too
  fs::remove(dir / "cases.tsv");
  const Result rows = run("sweep " + changed.string() + " --jobs 2 --resume --out " + dir.string());
  EXPECT_EQ(rows.status, 2) << rows.output;
  EXPECT_NE(rows.output.find("the journal's case"), std::string::npos) << rows.output;
  // the unchanged sweep resumes (nothing left to compute) and writes the same table
  const Result same = run("sweep " + spec.string() + " --jobs 2 --resume --out " + dir.string());
  EXPECT_EQ(same.status, 0) << same.output;
  EXPECT_EQ(slurp(dir / "results.csv"), table);
}

TEST(SweepResume, AFreshSweepIntoAFolderThatHoldsOneIsRefusedUnlessOverwritten) {
  const fs::path spec = write_spec("small", kSmallSweep), dir = scratch("again");
  ASSERT_EQ(run("sweep " + spec.string() + " --jobs 2 --out " + dir.string()).status, 0);
  EXPECT_EQ(run("sweep " + spec.string() + " --jobs 2 --out " + dir.string()).status, 2);
  const Result r = run("sweep " + spec.string() + " --jobs 2 --overwrite --out " + dir.string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(slurp(dir / "results.csv"), reference_table());
}

// a command started as a child process, its output thrown away
pid_t spawn(const std::vector<std::string>& args) {
  std::vector<std::string> words = {ELEVSIM_BIN};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, words[0].c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

// the files in dir whose names hold `part`
size_t entries_with(const fs::path& dir, const std::string& part) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename().string().find(part) != std::string::npos;
  return n;
}

TEST(Interrupt, ASignalledRunLeavesNoStagingAndExitsWithTheSignalsStatus) {
  // SIGTERM and SIGINT while run works (its staging folder there): 143 and 130, nothing beside --out
  for (int sig : {SIGTERM, SIGINT}) {
    const fs::path parent = scratch("interrupted_" + std::to_string(sig));
    fs::create_directories(parent);
    const fs::path out = parent / "out";
    const pid_t pid = spawn({"run", "--duration", "600", "--warmup", "2", "--out", out.string()});
    ASSERT_GT(pid, 0);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (entries_with(parent, ".partial-") == 0 && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_EQ(entries_with(parent, ".partial-"), 1u) << "no staging folder seen";
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // into the simulation
    kill(pid, sig);
    int st = 0;
    waitpid(pid, &st, 0);
    ASSERT_TRUE(WIFEXITED(st)) << "killed by the signal, not exited";
    EXPECT_EQ(WEXITSTATUS(st), 128 + sig);
    EXPECT_FALSE(fs::exists(out));
    EXPECT_EQ(std::distance(fs::directory_iterator(parent), fs::directory_iterator()), 0) << "left beside --out";
  }
}

}  // namespace
