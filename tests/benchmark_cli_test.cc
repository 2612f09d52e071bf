// elevsim benchmark as a user meets it: bad flags, and the statistics of a
// small real run checked against its own case rows.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli_process.h"

namespace {

namespace fs = std::filesystem;

using elevsim::cli::Result;

Result run(const std::string& args) { return elevsim::cli::run("benchmark " + args); }

using elevsim::cli::scratch;

std::string read(const fs::path& p) { return elevsim::cli::read_file(p); }

const std::string kSmallRun = "--load light --seeds 1-2 --duration 4 --warmup 1 ";

TEST(BenchmarkCli, BadFlagsExitWithStatusTwoAndWriteNothing) {
  const fs::path out = scratch("bad");
  for (const std::string bad :
       {"--seeds 5-2", "--seeds 3-3", "--seeds 1-x", "--seeds 7", "--jobs 0", "--controllers passive,nope",
        "--preparation-seed 3 --seeds 1-5", "--seeds 999990-1000010", "--seeds 1001000-1001001", "--load medium",
        "--duration 4 --warmup 4", "--controllers lqg --reference im-smc", "--reference passive",
        "--reference nosuch"}) {
    const Result r = run(bad + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << bad << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << bad;
  }
  for (const auto& e : fs::directory_iterator(out.parent_path()))  // no staging folder left behind
    EXPECT_EQ(e.path().filename().string().rfind(".elevsim_benchmark_bad.partial", 0), std::string::npos);
}

TEST(BenchmarkCli, TwoSeedsGiveStatisticsOfTheCaseRowsAndTheSameBytesWithOneOrTwoJobs) {
  const fs::path one = scratch("jobs1"), two = scratch("jobs2");
  const Result r1 = run(kSmallRun + "--controllers passive,lqg --jobs 1 --out " + one.string());
  ASSERT_EQ(r1.status, 0) << r1.output;
  const Result r2 = run(kSmallRun + "--controllers lqg --jobs 2 --out " + two.string());  // passive is always in
  ASSERT_EQ(r2.status, 0) << r2.output;
  EXPECT_EQ(read(one / "benchmark.json"), read(two / "benchmark.json"));
  EXPECT_EQ(read(one / "benchmark.csv"), read(two / "benchmark.csv"));

  const auto j = nlohmann::json::parse(read(one / "benchmark.json"));
  EXPECT_EQ(j["seeds"], nlohmann::json({1, 2}));
  const auto& prep = j["preparation"];
  EXPECT_EQ(prep["seed"].get<uint64_t>(), 1000000u);
  EXPECT_EQ(prep["ga_lqr_training_rail_seed"].get<uint64_t>(), 1001000u);
  EXPECT_EQ(prep["im_smc_identification_seed"].get<uint64_t>(), 1002000u);
  ASSERT_EQ(j["cases"].size(), 4u);  // passive and lqg on seeds 1 and 2
  double sum_max = 0, sum_rms = 0;
  for (const auto& c : j["cases"]) {
    EXPECT_EQ(c["load"], "light");
    for (const char* k : {"acceleration", "displacement", "angle", "angular_acceleration"})
      for (const char* s : {"max", "rms", "fp"}) EXPECT_GT(c["indicators"][k][s].get<double>(), 0) << k << s;
    EXPECT_TRUE(c["indicators"].contains("force"));
    if (c["controller"] == "passive") {
      EXPECT_TRUE(c["reduction_percent"].empty());
      continue;
    }
    sum_max += c["reduction_percent"]["acceleration"]["max"].get<double>();
    sum_rms += c["reduction_percent"]["acceleration"]["rms"].get<double>();
  }
  const auto& acc = j["summary"]["light"]["lqg"]["acceleration"];
  EXPECT_EQ(acc["max"]["n"].get<int>(), 2);
  EXPECT_EQ(acc["rms"]["n"].get<int>(), 2);
  EXPECT_NEAR(acc["max"]["mean"].get<double>(), sum_max / 2, 1e-9);
  EXPECT_NEAR(acc["rms"]["mean"].get<double>(), sum_rms / 2, 1e-9);
  for (const char* s : {"max", "rms"}) {
    EXPECT_GE(acc[s]["std"].get<double>(), 0);
    EXPECT_LE(acc[s]["ci95"][0].get<double>(), acc[s]["mean"].get<double>());
    EXPECT_GE(acc[s]["ci95"][1].get<double>(), acc[s]["mean"].get<double>());
  }
  EXPECT_FALSE(j["summary"]["light"].contains("passive"));  // the baseline's reduction is zero by definition
  EXPECT_EQ(j["summary_values"]["light"]["passive"]["acceleration"]["rms"]["n"].get<int>(), 2);
  EXPECT_TRUE(j["paired_vs_reference"].empty());  // no im-smc in the run
  EXPECT_TRUE(j["units"].contains("reduction_percent"));

  std::ifstream csv(one / "benchmark.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("case,load,controller,seed,acceleration_max_m_s2,acceleration_rms_m_s2", 0), 0u) << header;
  EXPECT_NE(header.find("acceleration_rms_reduction_percent"), std::string::npos);
  // the floor's ride in its columns, each the case's value in benchmark.json
  std::vector<std::string> names;
  for (std::istringstream h(header); std::getline(h, line, ',');) names.push_back(line);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    EXPECT_NE(it, names.end()) << name;
    return it - names.begin();
  };
  const long a95 = column("floor_a95_pk_pk_m_s2"), wd = column("floor_wd_rms_m_s2"),
             floor_rms = column("floor_acceleration_rms_m_s2");
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    for (std::istringstream l(line); std::getline(l, line, ',');) f.push_back(line);
    const auto& c = j["cases"][rows];
    ASSERT_GT(static_cast<long>(f.size()), a95);
    EXPECT_NEAR(std::stod(f[a95]), c["indicators"]["ride_quality"]["floor"]["a95_pk_pk"].get<double>(), 1e-9);
    EXPECT_NEAR(std::stod(f[wd]), c["indicators"]["ride_quality"]["floor"]["wd_rms"].get<double>(), 1e-9);
    EXPECT_NEAR(std::stod(f[floor_rms]), c["indicators"]["floor_acceleration"]["rms"].get<double>(), 1e-9);
    ++rows;
  }
  EXPECT_EQ(rows, 4);
  const std::string md = read(one / "report.md");
  EXPECT_NE(md.find("| lqg |"), std::string::npos) << md;
  EXPECT_NE(md.find("1000000"), std::string::npos);
}

TEST(BenchmarkCli, PairedDifferencesAgainstImSmcAreTakenSeedBySeedAsControllerMinusReference) {
  const fs::path out = scratch("paired");
  const Result r = run(kSmallRun + "--controllers passive,lqg,im-smc --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(read(out / "benchmark.json"));
  std::map<uint64_t, double> smc, lqg;
  for (const auto& c : j["cases"]) {
    if (c["controller"] == "passive") continue;
    (c["controller"] == "im-smc" ? smc : lqg)[c["seed"].get<uint64_t>()] =
        c["reduction_percent"]["acceleration"]["rms"].get<double>();
  }
  ASSERT_EQ(smc.size(), 2u);
  const auto& d = j["paired_vs_reference"]["light"]["lqg"]["acceleration"]["rms"];
  EXPECT_EQ(d["n"].get<int>(), 2);
  EXPECT_NEAR(d["mean"].get<double>(), 0.5 * ((lqg[1] - smc[1]) + (lqg[2] - smc[2])), 1e-9);  // lqg - im-smc
  // n = 2: half width t_{0.975,1} |d1 - d2| / 2
  const double half = 12.7062047 * std::abs((smc[1] - lqg[1]) - (smc[2] - lqg[2])) / 2;
  EXPECT_NEAR(d["ci95"][1].get<double>() - d["mean"].get<double>(), half, 1e-5 * (1 + half));
  EXPECT_FALSE(j["paired_vs_reference"]["light"].contains("im-smc"));
  EXPECT_TRUE(j["preparation"]["loads"]["light"]["im-smc"].contains("identified"));
  EXPECT_EQ(j["paired_reference"], "im-smc");
  EXPECT_EQ(j["sensors"]["set"], "typical");  // the benchmark's default set, at the top level
  // the figures: the reductions over the seeds, and the paired differences, linked from the report
  const std::string md = read(out / "report.md");
  for (const char* png : {"light_acceleration_reduction.png", "light_paired_vs_im-smc.png"}) {
    EXPECT_GT(fs::file_size(out / png), 1000u) << png;
    EXPECT_NE(md.find(std::string("](") + png + ")"), std::string::npos) << png << "\n" << md;
  }
  // the answer first: the law with the highest mean RMS reduction, ahead of the
  // other by their paired difference; then the conditions
  const auto mean = [&](const char* c) {
    return j["summary"]["light"][c]["acceleration"]["rms"]["mean"].get<double>();
  };
  const std::string best = mean("im-smc") > mean("lqg") ? "im-smc" : "lqg", other = best == "im-smc" ? "lqg" : "im-smc";
  const std::string first = md.substr(0, md.find("\n\n", md.find("\n\n") + 2));
  EXPECT_NE(first.find("light car: `" + best + "` reduces the RMS"), std::string::npos) << md;
  EXPECT_NE(first.find("ahead of `" + other + "`"), std::string::npos) << md;
  EXPECT_LT(md.find("reduces the RMS"),
            md.find("Conditions: sensor set `typical` (sensor noise on, sensor offsets on)"))
      << md;
  EXPECT_NE(md.find("design basis `identified`"), std::string::npos) << md;
  EXPECT_NE(md.find("| controller − im-smc, RMS (points) |"), std::string::npos) << md;
  // the floor's table: lqg's Wd RMS is the mean of its cases'
  EXPECT_NE(md.find("### light car: the floor, where passengers stand"), std::string::npos) << md;
  double wd = 0;
  int n = 0;
  for (const auto& c : j["cases"])
    if (c["controller"] == "lqg") wd += c["indicators"]["ride_quality"]["floor"]["wd_rms"].get<double>(), ++n;
  const size_t row = md.find("| lqg | ", md.find("### light car: the floor"));
  ASSERT_NE(row, std::string::npos) << md;
  const std::string line = md.substr(row, md.find('\n', row) - row);
  char expect[32];
  std::snprintf(expect, sizeof expect, " %.3g ± ", wd / n);
  EXPECT_NE(line.find(expect), std::string::npos) << line << " (expected the Wd column to hold" << expect << ")";
  EXPECT_NE(md.find("Lowest floor Wd RMS among the laws a car can run: `"), std::string::npos) << md;
}

TEST(BenchmarkCli, AReferenceOfTheUsersChoiceTurnsThePairedColumnToIt) {
  // --reference lqg: each controller minus lqg; the same cases as with the
  // default reference, so skyhook - lqg is read from the cases themselves
  const fs::path out = scratch("reference");
  const Result r = run(kSmallRun + "--controllers passive,skyhook,lqg --reference lqg --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(read(out / "benchmark.json"));
  EXPECT_EQ(j["paired_reference"], "lqg");
  std::map<uint64_t, double> sky, lqg;
  for (const auto& c : j["cases"])
    if (c["controller"] != "passive")
      (c["controller"] == "lqg" ? lqg : sky)[c["seed"].get<uint64_t>()] =
          c["reduction_percent"]["acceleration"]["rms"].get<double>();
  const auto& d = j["paired_vs_reference"]["light"]["skyhook"]["acceleration"]["rms"];
  EXPECT_NEAR(d["mean"].get<double>(), 0.5 * ((sky[1] - lqg[1]) + (sky[2] - lqg[2])), 1e-9);
  EXPECT_FALSE(j["paired_vs_reference"]["light"].contains("lqg"));
  EXPECT_GT(fs::file_size(out / "light_paired_vs_lqg.png"), 1000u);
  EXPECT_NE(read(out / "report.md").find("| controller − lqg, RMS (points) |"), std::string::npos);
}

}  // namespace
