// --design-model as a user meets it: the basis recorded with the results, the
// identified model a run designs lqg on saved and loaded back to the same run,
// a model without the outputs the design needs refused naming the file, and a
// bad value refused on every command that takes it, with nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli_process.h"

namespace {

namespace fs = std::filesystem;
using elevsim::cli::Result;
using elevsim::cli::run;
using elevsim::cli::scratch;

const std::string kShortRun = "--duration 3 --warmup 1 --seed 3 ";

std::string contents(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

nlohmann::json metrics(const fs::path& dir) { return nlohmann::json::parse(std::ifstream(dir / "metrics.json")); }

void expect_refused(const std::string& args, const std::string& fragment, const fs::path& out) {
  const Result r = run(args);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(fragment), std::string::npos) << args << "\n" << r.output;
  EXPECT_FALSE(fs::exists(out)) << "partial output for " << args;
}

TEST(CliDesignBasis, LqgRecordsItsBasisAndTheIdentifiedModelItWasDesignedOnLoadsBackToTheSameRun) {
  const fs::path id = scratch("lqg_identified"), an = scratch("lqg_analytic"), again = scratch("lqg_again");
  const Result a = run("run --controller lqg " + kShortRun + "--out " + id.string());  // the default basis
  ASSERT_EQ(a.status, 0) << a.output;
  const Result b = run("run --controller lqg --design-model analytic " + kShortRun + "--out " + an.string());
  ASSERT_EQ(b.status, 0) << b.output;
  EXPECT_EQ(metrics(id)["control"]["design_model"], "identified");
  EXPECT_EQ(metrics(an)["control"]["design_model"], "analytic");
  ASSERT_TRUE(fs::exists(id / "identified_model.json"));   // the model it was designed on, for reuse
  EXPECT_FALSE(fs::exists(an / "identified_model.json"));  // the analytic basis identifies nothing
  EXPECT_NE(contents(id / "timeseries.csv"), contents(an / "timeseries.csv"));
  const Result c = run("run --controller lqg --identified " + (id / "identified_model.json").string() + " " +
                       kShortRun + "--out " + again.string());
  ASSERT_EQ(c.status, 0) << c.output;
  EXPECT_EQ(contents(again / "timeseries.csv"), contents(id / "timeseries.csv"));

  // the same model without its gap outputs cannot give lqg's sensors: refused naming the file and the output
  auto model = nlohmann::json::parse(std::ifstream(id / "identified_model.json"));
  auto& ss = model["state_space"];
  ss["C"] = nlohmann::json(std::vector<nlohmann::json>(ss["C"].begin(), ss["C"].begin() + 4));
  ss["D"] = nlohmann::json(std::vector<nlohmann::json>(ss["D"].begin(), ss["D"].begin() + 4));
  model["outputs"] = {"x_c", "theta", "a_com", "theta_ddot"};
  const fs::path file = scratch("no_gaps_model.json");
  std::ofstream(file) << model.dump();
  const fs::path bad = scratch("no_gaps_run");
  expect_refused("run --controller lqg --identified " + file.string() + " " + kShortRun + "--out " + bad.string(),
                 file.string(), bad);
  expect_refused("run --controller lqg --identified " + file.string() + " " + kShortRun + "--out " + bad.string(),
                 "gap1", bad);
}

TEST(CliDesignBasis, ABadValueExitsWithStatus2NamingTheFlagOnEveryCommand) {
  const fs::path bad = scratch("bad_basis");
  for (const std::string cmd : {"run --controller lqg", "compare --controllers passive,lqg", "render --controller lqg",
                                "benchmark --controllers lqg --seeds 1-2", "trip --controller lqg"})
    expect_refused(cmd + " --design-model exact --out " + bad.string(), "--design-model", bad);
  const fs::path sweep = scratch("bad_basis.toml");
  std::ofstream(sweep) << "[grid]\ncontroller = [\"lqg\"]\ndesign_model = [\"exact\"]\n";
  expect_refused("sweep " + sweep.string() + " --out " + bad.string(), "grid.design_model", bad);
}

TEST(CliDesignBasis, ASweepVariesTheBasisOfTheControllersThatHaveOne) {
  const fs::path file = scratch("basis.toml");
  std::ofstream(file) << "[grid]\ncontroller = [\"passive\", \"lqg\", \"im-smc\"]\n"
                         "design_model = [\"identified\", \"analytic\"]\n";
  const Result r = run("sweep " + file.string() + " --dry-run");
  ASSERT_EQ(r.status, 0) << r.output;
  // passive and im-smc have no design basis: their identified cases only
  EXPECT_NE(r.output.find("4 cases"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" design_model "), std::string::npos) << r.output;
  // the four trip columns between the experiment and the basis are empty without a trip
  EXPECT_NE(r.output.find(" lqg 0 0.005 on 1 30 off installation     analytic "), std::string::npos) << r.output;
}

}  // namespace
