// ga-skyhook as a user meets it: `run` tunes the gains and writes
// ga_skyhook_gains.json, which `--skyhook-gains` reads back into the same run;
// skyhook's hand gains loaded into ga-skyhook give skyhook's own run; bad gains
// files refused by run, compare and benchmark, naming the file and the key.
// (Tuning itself: tests/ga_skyhook_test.cc; the file's reader: controller_files.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "common/input_error.h"
#include "controllers/tuning/ga_skyhook_tuning.h"
#include "tests/cli_process.h"

namespace {

namespace fs = std::filesystem;
using namespace elevsim::cli;  // Result, run, scratch

const std::string kShortRun = "--duration 4 --warmup 1 --seed 3 ";

nlohmann::json read_json(const fs::path& f) { return nlohmann::json::parse(std::ifstream(f)); }

fs::path gains_file(const std::string& name, const nlohmann::json& gains) {
  const fs::path f = scratch(name + ".json");
  std::ofstream(f) << nlohmann::json{{"format", "elevsim-skyhook-gains-1"}, {"gains", gains}}.dump();
  return f;
}

// skyhook's hand gains (controllers/laws/skyhook_controller.h)
nlohmann::json hand_gains() { return {{"c_x", 1.2e4}, {"c_theta", 2.4e4}, {"tau_s", 1.0}, {"tilt_tau_s", 1.0}}; }

void expect_same_indicators(const nlohmann::json& a, const nlohmann::json& b) {
  for (const char* k : {"acceleration", "displacement", "angle", "angular_acceleration"})
    for (const char* f : {"max", "rms"}) EXPECT_EQ(a[k][f], b[k][f]) << k << " " << f;
}

TEST(CliGaSkyhook, RunTunesAndWritesTheGainsWhichLoadBackIntoTheSameRun) {
  const fs::path tuned = scratch("tuned"), again = scratch("again");
  const Result a = run("run --controller ga-skyhook " + kShortRun + "--out " + tuned.string());
  ASSERT_EQ(a.status, 0) << a.output;
  const fs::path file = tuned / "ga_skyhook_gains.json";
  ASSERT_TRUE(fs::exists(file));
  const auto written = read_json(file);
  EXPECT_EQ(written["format"], "elevsim-skyhook-gains-1");
  EXPECT_EQ(written["units"]["c_x"], "N s/m");
  const auto ma = read_json(tuned / "metrics.json");
  const auto& training = ma["controller_preparation"]["skyhook_training"];
  EXPECT_EQ(training["rail_seed"], 1003);  // GA-LQR's training rail: seed + 1000
  EXPECT_LE(training["cost_m_s2"].get<double>(), training["hand_gains_cost_m_s2"].get<double>());
  EXPECT_EQ(ma["controller_preparation"]["skyhook_gains"], written);
  const Result b =
      run("run --controller ga-skyhook --skyhook-gains " + file.string() + " " + kShortRun + "--out " + again.string());
  ASSERT_EQ(b.status, 0) << b.output;
  const auto mb = read_json(again / "metrics.json");
  EXPECT_EQ(mb["controller_preparation"]["skyhook_gains"]["gains"], written["gains"]);
  EXPECT_EQ(mb["controller_preparation"]["skyhook_gains_from"], file.string());
  EXPECT_FALSE(fs::exists(again / "ga_skyhook_gains.json"));  // loaded, not tuned: nothing new to save
  expect_same_indicators(ma, mb);
}

TEST(CliGaSkyhook, TheHandGainsLoadedIntoGaSkyhookGiveSkyhooksOwnRun) {
  const fs::path sky = scratch("skyhook"), ga = scratch("ga_hand");
  const Result a = run("run --controller skyhook " + kShortRun + "--out " + sky.string());
  ASSERT_EQ(a.status, 0) << a.output;
  const Result b = run("run --controller ga-skyhook --skyhook-gains " + gains_file("hand", hand_gains()).string() +
                       " " + kShortRun + "--out " + ga.string());
  ASSERT_EQ(b.status, 0) << b.output;
  expect_same_indicators(read_json(sky / "metrics.json"), read_json(ga / "metrics.json"));
  // other gains, another run: the file is read, not ignored
  nlohmann::json other = hand_gains();
  other["c_x"] = 4e4;
  const fs::path o = scratch("ga_other");
  const Result c = run("run --controller ga-skyhook --skyhook-gains " + gains_file("other", other).string() + " " +
                       kShortRun + "--out " + o.string());
  ASSERT_EQ(c.status, 0) << c.output;
  EXPECT_NE(read_json(o / "metrics.json")["acceleration"]["rms"],
            read_json(ga / "metrics.json")["acceleration"]["rms"]);
}

TEST(CliGaSkyhook, BadGainsFilesExitWithStatus2NamingTheFileAndKeyAndWriteNothing) {
  nlohmann::json negative = hand_gains();
  negative["c_theta"] = -1.0;
  nlohmann::json zero_tau = hand_gains();
  zero_tau["tau_s"] = 0.0;
  nlohmann::json missing = hand_gains();
  missing.erase("c_x");
  const fs::path not_gains = scratch("smc.json");
  std::ofstream(not_gains) << R"({"format": "elevsim-smc-parameters-1", "parameters": {}})";
  const fs::path not_json = scratch("broken.json");
  std::ofstream(not_json) << "{ c_x: ";
  const struct {
    fs::path file;
    std::string says;
  } cases[] = {{gains_file("negative", negative), "gains.c_theta must be zero or positive (N m s/rad)"},
               {gains_file("zero_tau", zero_tau), "gains.tau_s must be positive (s)"},
               {gains_file("missing", missing), "gains.c_x must be a number (N s/m)"},
               {not_gains, "not a skyhook gains file"},
               {not_json, "not JSON"}};
  const std::string commands[] = {"run --controller ga-skyhook " + kShortRun,
                                  "compare --load light --controllers passive,ga-skyhook " + kShortRun,
                                  "benchmark --load light --seeds 1-2 --duration 4 --warmup 1 "
                                  "--controllers passive,ga-skyhook "};
  for (const auto& cmd : commands)
    for (const auto& c : cases) {
      const fs::path out = scratch("bad_out");
      const Result r = run(cmd + "--skyhook-gains " + c.file.string() + " --out " + out.string());
      EXPECT_EQ(r.status, 2) << cmd << r.output;
      EXPECT_NE(r.output.find(c.file.string() + ": " + c.says), std::string::npos) << cmd << r.output;
      EXPECT_FALSE(fs::exists(out)) << cmd << c.file;
    }
}

// the file's writer and reader, without the command: every gain back bit for bit
TEST(SkyhookGainsFile, RoundTripsEveryGain) {
  elevsim::SkyhookOptions o;
  o.c_x = 12345.678901234567;
  o.c_theta = 0.1 + 0.2;
  o.tau_s = 1.0 / 3.0;
  o.tilt_tau_s = 2.718281828459045;
  const fs::path f = scratch("round_trip.json");
  std::ofstream(f) << elevsim::skyhook_gains_json(o).dump(2);
  const elevsim::SkyhookOptions back = elevsim::load_skyhook_gains(f.string(), {});
  EXPECT_EQ(back.c_x, o.c_x);
  EXPECT_EQ(back.c_theta, o.c_theta);
  EXPECT_EQ(back.tau_s, o.tau_s);
  EXPECT_EQ(back.tilt_tau_s, o.tilt_tau_s);
  EXPECT_THROW(elevsim::load_skyhook_gains(scratch("nowhere.json").string(), {}), elevsim::InputError);
}

}  // namespace
