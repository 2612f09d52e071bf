// ga-smc as a user meets it: parameters loaded from a file, bad parameter
// files refused before any identification, and the hand parameters loaded into
// ga-smc giving im-smc's own run. (Tuning itself: tests/ga_smc_test.cc.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli_process.h"

namespace {

namespace fs = std::filesystem;
using namespace elevsim::cli;  // Result, run, scratch

const std::string kShortRun = "--duration 4 --warmup 1 --seed 3 ";

fs::path parameters_file(const std::string& name, const nlohmann::json& parameters) {
  const fs::path f = scratch(name + ".json");
  std::ofstream(f) << nlohmann::json{{"format", "elevsim-smc-parameters-1"}, {"parameters", parameters}}.dump();
  return f;
}

// IM-SMC's hand parameters (controllers/laws/im_smc_controller.h)
nlohmann::json hand_parameters() {
  return {{"lambda_x", 2.0}, {"lambda_theta", 2.0}, {"q", 20.0},   {"eta", 2e-3},
          {"delta", 1e-4},   {"mu", 1e-3},          {"horizon", 2}};
}

TEST(CliGaSmc, TheHandParametersLoadedIntoGaSmcGiveImSmcsOwnRun) {
  const fs::path file = parameters_file("hand", hand_parameters());
  const fs::path smc = scratch("im_smc"), ga = scratch("ga_smc");
  // im-smc first: its identified model is then used by both, so that only the law's parameters could differ
  const Result a = run("run --controller im-smc " + kShortRun + "--out " + smc.string());
  ASSERT_EQ(a.status, 0) << a.output;
  const std::string model = (smc / "identified_model.json").string();
  const Result b = run("run --controller ga-smc --smc-parameters " + file.string() + " --identified " + model + " " +
                       kShortRun + "--out " + ga.string());
  ASSERT_EQ(b.status, 0) << b.output;
  const Result c = run("run --controller im-smc --identified " + model + " " + kShortRun + "--out " +
                       scratch("im_smc_again").string());
  ASSERT_EQ(c.status, 0) << c.output;
  const auto mg = nlohmann::json::parse(std::ifstream(ga / "metrics.json"));
  const auto mi = nlohmann::json::parse(std::ifstream(elevsim::cli::scratch_root() / "im_smc_again" / "metrics.json"));
  EXPECT_EQ(mg["controller"], "ga-smc");
  EXPECT_EQ(mg["controller_preparation"]["smc_parameters"]["parameters"], hand_parameters());
  EXPECT_EQ(mg["controller_preparation"]["smc_parameters_from"], file.string());
  EXPECT_FALSE(fs::exists(ga / "ga_smc_parameters.json"));  // loaded, not tuned: nothing new to save
  for (const char* k : {"acceleration", "displacement", "angle", "angular_acceleration"})
    for (const char* f : {"max", "rms"}) EXPECT_EQ(mg[k][f], mi[k][f]) << k << " " << f;
  // and other parameters give another run (the file is read, not ignored)
  nlohmann::json p = hand_parameters();
  p["q"] = 5.0;
  p["lambda_x"] = 0.5;
  const fs::path other = scratch("other_run");
  const Result d = run("run --controller ga-smc --smc-parameters " + parameters_file("other", p).string() +
                       " --identified " + model + " " + kShortRun + "--out " + other.string());
  ASSERT_EQ(d.status, 0) << d.output;
  const auto mo = nlohmann::json::parse(std::ifstream(other / "metrics.json"));
  EXPECT_NE(mo["acceleration"]["rms"], mg["acceleration"]["rms"]);
}

TEST(CliGaSmc, BadParameterFilesExitWithStatus2NamingTheFileAndKeyAndWriteNothing) {
  nlohmann::json negative = hand_parameters();
  negative["lambda_x"] = -1.0;
  nlohmann::json missing = hand_parameters();
  missing.erase("eta");
  const fs::path not_params = scratch("weights.json");
  std::ofstream(not_params) << R"({"format": "elevsim-lqr-weights-1", "q": {}, "r": 1})";
  const struct {
    fs::path file;
    std::string says;
  } cases[] = {{parameters_file("negative", negative), "parameters.lambda_x must be"},
               {parameters_file("missing", missing), "parameters.eta must be a number"},
               {not_params, "not an IM-SMC parameters file"}};
  for (const auto& c : cases) {
    const fs::path out = scratch("bad_run");
    const Result r =
        run("run --controller ga-smc --smc-parameters " + c.file.string() + " " + kShortRun + "--out " + out.string());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(c.file.string() + ": " + c.says), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.file;
  }
}

}  // namespace
