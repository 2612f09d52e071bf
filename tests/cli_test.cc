// The elevsim command as a user meets it: exit status, messages, no partial output.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

struct Result {
  int status;
  std::string output;
};

Result run(const std::string& args) {
  const std::string cmd = std::string(ELEVSIM_BIN) + " " + args + " 2>&1";
  Result r{0, ""};
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p)) r.output.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("elevsim_cli_" + name);
  fs::remove_all(p);
  return p;
}

TEST(Cli, RunWritesTimeseriesAndMetrics) {
  const fs::path out = scratch("run");
  const Result r = run("run --duration 12 --warmup 2 --seed 4 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream csv(out / "timeseries.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t,x_c,theta,a_com,a_floor,theta_ddot,x1,x2,x3,x4,xr1,xr2,xr3,xr4,vr1,vr2,vr3,vr4,u1,u2,u3,u4", 0), 0u);
  const auto m = nlohmann::json::parse(std::ifstream(out / "metrics.json"));
  for (const char* k : {"acceleration", "displacement", "angle", "angular_acceleration"})
    for (const char* f : {"max", "rms", "fp", "fp_hz", "band_hz"}) EXPECT_TRUE(m[k].contains(f)) << k << f;
  EXPECT_NEAR(m["window_s"][0].get<double>(), 2.0, 1e-9);
  EXPECT_GT(m["acceleration"]["rms"].get<double>(), 0.0);
  // the same seed gives the same result
  const fs::path again = scratch("run_again");
  ASSERT_EQ(run("run --duration 12 --warmup 2 --seed 4 --out " + again.string()).status, 0);
  std::ifstream a(out / "timeseries.csv"), b(again / "timeseries.csv");
  EXPECT_TRUE(std::equal(std::istreambuf_iterator<char>(a), {}, std::istreambuf_iterator<char>(b)));
}

TEST(Cli, DefaultRailIsCalibratedToTable3) {
  // passive light car on the default rail: acceleration RMS near the paper's 0.027 m/s^2
  const fs::path out = scratch("calibration");
  ASSERT_EQ(run("run --out " + out.string()).status, 0);
  const auto m = nlohmann::json::parse(std::ifstream(out / "metrics.json"));
  EXPECT_NEAR(m["acceleration"]["rms"].get<double>(), 0.027, 0.0027);
}

TEST(Cli, CrosscheckJson) {
  const fs::path json = scratch("cc.json");
  const Result r = run("crosscheck --load heavy --duration 4 --json " + json.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(std::ifstream(json));
  EXPECT_EQ(j["load"], "heavy");
  ASSERT_EQ(j["modes"].size(), 6u);
  for (const auto& m : j["modes"]) {
    EXPECT_NEAR(m["engine_hz"].get<double>() / m["analytic_hz"].get<double>(), 1.0, 0.005);
  }
  EXPECT_LT(j["acceleration_nrmse"].get<double>(), 0.01);
}

void expect_usage_error(const std::string& args, const std::string& fragment, const fs::path& out) {
  const Result r = run(args);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(fragment), std::string::npos) << args << "\n" << r.output;
  EXPECT_FALSE(fs::exists(out)) << "partial output for " << args;
}

TEST(Cli, BadInputExitsWithStatus2AndWritesNothing) {
  const fs::path out = scratch("bad");
  const std::string o = " --out " + out.string();
  expect_usage_error("run --frobnicate" + o, "--frobnicate", out);
  expect_usage_error("run --load medium" + o, "--load", out);
  expect_usage_error("run --mass -3" + o, "--mass", out);
  expect_usage_error("run --rail pink" + o, "unknown profile 'pink'", out);
  expect_usage_error("run --mjcf /nonexistent/car.xml" + o, "/nonexistent/car.xml", out);
  const fs::path bad_xml = scratch("bad.xml");
  std::ofstream(bad_xml) << "<mujoco><worldbody><body></mujoco>";
  expect_usage_error("run --mjcf " + bad_xml.string() + o, bad_xml.string(), out);
  const fs::path csv = scratch("rail.csv");
  std::ofstream(csv) << "height,left,right\n0,0,0\n1,NaN,0\n";
  expect_usage_error("run --rail csv:" + csv.string() + o, csv.string() + ":3", out);
  expect_usage_error("run --duration 5 --warmup 6" + o, "--warmup", out);
  expect_usage_error("", "", out);
}

TEST(Cli, HelpExplainsEveryFlag) {
  const Result r = run("run --help");
  EXPECT_EQ(r.status, 0);
  for (const char* f : {"--load", "--mass", "--inertia", "--mjcf", "--rail", "--seed", "--speed", "--duration",
                        "--controller", "--out", "(m/s)", "(kg)"})
    EXPECT_NE(r.output.find(f), std::string::npos) << f;
}

}  // namespace
