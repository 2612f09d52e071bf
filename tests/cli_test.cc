// The elevsim command as a user meets it: exit status, messages, no partial output.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "render/video_writer.h"
#include "tests/cli_process.h"

namespace {

namespace fs = std::filesystem;

using elevsim::cli::expect_usage_error;
using elevsim::cli::Result;
using elevsim::cli::run;
using elevsim::cli::scratch;

TEST(Cli, VersionNamesTheVersionAndTheCommit) {
  const Result r = run("--version");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.rfind("elevsim 0.", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("(commit "), std::string::npos) << r.output;
}

TEST(Cli, RunWritesTimeseriesAndMetrics) {
  const fs::path out = scratch("run");
  const Result r = run("run --duration 12 --warmup 2 --seed 4 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream csv(out / "timeseries.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(
      header.rfind("t,x_c,theta,a_com,a_floor,theta_ddot,x1,x2,x3,x4,xr1,xr2,xr3,xr4,vr1,vr2,vr3,vr4,u1,u2,u3,u4", 0),
      0u);
  const auto m = nlohmann::json::parse(std::ifstream(out / "metrics.json"));
  for (const char* k : {"acceleration", "displacement", "angle", "angular_acceleration"})
    for (const char* f : {"max", "rms", "fp", "fp_hz", "band_hz"}) EXPECT_TRUE(m[k].contains(f)) << k << f;
  EXPECT_NEAR(m["window_s"][0].get<double>(), 2.0, 1e-9);
  for (const char* where : {"floor", "com"})
    for (const char* f : {"max_pk_pk", "a95_pk_pk", "wd_rms", "vdv", "mtvv"})
      EXPECT_GT(m["ride_quality"][where][f].get<double>(), 0.0) << where << f;
  // peak-to-peak of a zero-mean signal exceeds its RMS
  EXPECT_GT(m["ride_quality"]["floor"]["max_pk_pk"].get<double>(),
            2 * m["ride_quality"]["floor"]["wd_rms"].get<double>());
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

TEST(Cli, StraightRailsGiveAQuietCar) {
  const fs::path out = scratch("none");
  const Result r = run("run --rail none --duration 12 --warmup 2 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto m = nlohmann::json::parse(std::ifstream(out / "metrics.json"));
  EXPECT_EQ(m["acceleration"]["max"].get<double>(), 0.0);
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

// the controllers of a comparison.json's rows, in order
std::vector<std::string> controllers_in(const nlohmann::json& comparison) {
  std::vector<std::string> names;
  for (const auto& row : comparison["rows"]) names.push_back(row["controller"]);
  return names;
}

TEST(Cli, BadInputExitsWithStatus2AndWritesNothing) {
  const fs::path out = scratch("bad");
  const std::string o = " --out " + out.string();
  expect_usage_error("run --frobnicate" + o, "--frobnicate", out);
  expect_usage_error("run --load medium" + o, "--load", out);
  expect_usage_error("run --mass -3" + o, "--mass", out);
  expect_usage_error("run --rail pink" + o,
                     "error: --rail: unknown profile 'pink' (use white, psd, joints, csv:FILE or none)", out);
  expect_usage_error("run --mjcf /nonexistent/car.xml" + o, "error: --mjcf /nonexistent/car.xml: no such file", out);
  const fs::path bad_xml = scratch("bad.xml");
  std::ofstream(bad_xml) << "<mujoco><worldbody><body></mujoco>";
  expect_usage_error("run --mjcf " + bad_xml.string() + o, bad_xml.string(), out);
  const fs::path csv = scratch("rail.csv");
  std::ofstream(csv) << "height,left,right\n0,0,0\n1,NaN,0\n";
  expect_usage_error("run --rail csv:" + csv.string() + o, csv.string() + ":3", out);
  expect_usage_error("run --duration 5 --warmup 6" + o, "--warmup", out);
  expect_usage_error("run --duration 1e7" + o, "samples (limit 5e7); shorten --duration or lower --speed", out);
  expect_usage_error("run --seed -1" + o, "--seed", out);
  expect_usage_error("run --duration 12 --warmup 2 --sample-rate 200" + o, "250 Hz", out);
  expect_usage_error("crosscheck --json /nonexistent/dir/cc.json" + o, "--json", out);
  expect_usage_error("run --rail white:fmin=100.001,fmax=100.002" + o, "no frequency bin", out);
  expect_usage_error("run --out /proc/elevsim-cannot-write",
                     "error: --out /proc/elevsim-cannot-write: cannot write in /proc (",
                     fs::path("/proc/elevsim-cannot-write"));
  const fs::path order = scratch("rail_order.csv");
  std::ofstream(order) << "height,left,right\n0,0,0\n# comment\n1,0,0\n1,0,0\n";
  expect_usage_error("run --rail csv:" + order.string() + o, order.string() + ":5", out);
  expect_usage_error("", "", out);
}

TEST(Cli, RangeErrorsNameTheFlagTheRangeAndTheUnitInOneLine) {
  const fs::path out = scratch("range");
  for (const auto& [args, says] : std::vector<std::pair<std::string, std::string>>{
           {"run --mass -5", "--mass: -5 is not allowed: must be positive (kg)"},
           {"run --inertia 0", "--inertia: 0 is not allowed: must be positive (kg m^2)"},
           {"run --force-limit 0.5", "--force-limit: 0.5 is not allowed: must be within 1..1e+06 (N)"},
           {"run --speed 31", "--speed: 31 is not allowed: must be within 0..30, above 0 (m/s)"},
           {"run --delay nan", "--delay: nan is not allowed: must be within 0..1 (s)"},
           {"run --rail-map-shift 0.5", "--rail-map-shift: 0.5 is not allowed: must be within -0.1..0.1 (s)"},
           {"run --online-id-p 2.5", "--online-id-p: 2.5 is not allowed: must be a whole number in 1..20 (samples)"},
           {"ride --data x.csv --column a --lowpass abc", "--lowpass: 'abc' is not a number: must be positive (Hz)"}}) {
    const Result r = run(args + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.output.find(says), std::string::npos) << args << "\n" << r.output;
    // no help text after the error, no bound written out in hundreds of digits
    EXPECT_EQ(r.output.find("OPTIONS"), std::string::npos) << r.output;
    EXPECT_LT(r.output.size(), 240u) << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
}

// a check below the command layer (cases/) names the options' field; the user
// reads the field's flag (apps/flag_names)
TEST(Cli, ACaseOptionsErrorReachesTheUserNamingTheFlag) {
  const fs::path out = scratch("bad_case_options");
  const std::string o = " --duration 2 --warmup 1 --out " + out.string();
  // any existing file: the experiment is refused before the model is read
  const std::string file = std::string(ELEVSIM_SOURCE_DIR) + "/models/sweeps/smoke.toml";
  expect_usage_error(
      "run --controller im-smc --commissioning paper --experiment parked --identified " + file + o,
      "error: --experiment, --commissioning and --smc-model are for the identification im-smc runs itself; "
      "--identified gives the model",
      out);
  const Result r = run("run --controller im-smc --smc lambda_x" + o);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("error: --smc: 'lambda_x' is not KEY=NUMBER"), std::string::npos) << r.output;
}

TEST(CliRun, ACarTheIntegratorCannotHoldExitsWithStatus3AndWritesNothing) {
  // a car of 1e-9 kg, or of 1e-6 kg m^2, has modes far beyond what RK4 holds at 1 ms
  for (const std::string& car : {std::string("--mass 1e-9"), std::string("--inertia 1e-6")}) {
    const fs::path out = scratch("unstable");
    const Result r = run("run " + car + " --duration 2 --warmup 1 --out " + out.string());
    EXPECT_EQ(r.status, 3) << car << "\n" << r.output;
    EXPECT_NE(r.output.find("the timestep 0.001 s is too long for the car's stiffest mode at"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("Hz"), std::string::npos);
    EXPECT_FALSE(fs::exists(out / "metrics.json")) << car;
    EXPECT_FALSE(fs::exists(out)) << car;
  }
}

TEST(Cli, HelpExplainsEveryFlag) {
  const Result r = run("run --help");
  EXPECT_EQ(r.status, 0);
  for (const char* f : {"--load", "--mass", "--inertia", "--mjcf", "--rail", "--seed", "--speed", "--duration",
                        "--controller", "--out", "(m/s)", "(kg)"})
    EXPECT_NE(r.output.find(f), std::string::npos) << f;
}

}  // namespace

namespace {

fs::path write_record(const std::string& name, double fs_hz, double seconds, double amp, double f_hz,
                      const std::string& corrupt = "") {
  const fs::path p = scratch(name);
  std::ofstream o(p);
  o << "time_s,acc_y\n";
  const int n = static_cast<int>(fs_hz * seconds);
  for (int i = 0; i < n; ++i) {
    const double t = i / fs_hz;
    if (!corrupt.empty() && i == 100) {
      o << corrupt << "\n";
      continue;
    }
    o << t << "," << amp * std::sin(2 * M_PI * f_hz * t) << "\n";
  }
  return p;
}

TEST(CliRide, SineRecordGivesClosedFormValues) {
  // 0.1 m/s^2 at 4 Hz: Wd factor 0.512 (ISO 2631-1 Table 3)
  const fs::path rec = write_record("ride_sine.csv", 1000, 40, 0.1, 4.0);
  const fs::path out = scratch("ride_out");
  const Result r = run("ride --data " + rec.string() + " --column acc_y --settle 10 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(std::ifstream(out / "ride.json"))["whole_run"];
  EXPECT_NEAR(j["wd_rms"].get<double>(), 0.1 * 0.512 / std::sqrt(2.0), 0.01 * 0.1 * 0.512);
  EXPECT_NEAR(j["max_pk_pk"].get<double>(), 2 * 0.1 * 0.512, 0.01 * 0.1 * 0.512);
  EXPECT_TRUE(j["assessment"]["max_pk_pk_ok"].get<bool>());
  EXPECT_TRUE(fs::exists(out / "ride.png"));
}

TEST(CliRide, BadRecordsExitWithStatus2AndWriteNothing) {
  const fs::path out = scratch("ride_bad");
  const std::string o = " --out " + out.string();
  const fs::path ok = write_record("ride_ok.csv", 1000, 5, 0.1, 4.0);
  expect_usage_error("ride --data " + ok.string() + " --column acc_x" + o, "no column 'acc_x'", out);
  const fs::path nan = write_record("ride_nan.csv", 1000, 5, 0.1, 4.0, "0.1,nan");
  expect_usage_error("ride --data " + nan.string() + " --column acc_y" + o, nan.string() + ":102", out);
  const fs::path jump = write_record("ride_jump.csv", 1000, 5, 0.1, 4.0, "0.2,0.0");
  expect_usage_error("ride --data " + jump.string() + " --column acc_y" + o, "not uniform", out);
  const fs::path slow = write_record("ride_slow.csv", 100, 30, 0.1, 4.0);
  expect_usage_error("ride --data " + slow.string() + " --column acc_y" + o, "250 Hz", out);
  expect_usage_error("ride --data /nonexistent.csv --column acc_y" + o, "/nonexistent.csv", out);
  expect_usage_error("ride --data " + ok.string() + " --column acc_y --limits custom" + o, "--limit-a95", out);
  expect_usage_error("ride --data " + ok.string() + " --column acc_y --settle 4.5" + o, "--settle", out);
  expect_usage_error("ride --data " + ok.string() + " --column acc_y --from 2 --to 2.5" + o, "at least 1 s", out);
  expect_usage_error("ride --data " + ok.string() + " --column acc_y --lowpass 600" + o, "--lowpass", out);
  const fs::path headless = scratch("ride_headless.csv");
  std::ofstream(headless) << "0,0.1\n0.001,0.2\n0.002,0.3\n";
  expect_usage_error("ride --data " + headless.string() + " --column acc_y" + o, "first row must name", out);
}

}  // namespace

namespace {

TEST(CliIdentify, IdentifiedModelRunsFreeAndMatchesTable1) {
  const fs::path out = scratch("identify");
  const Result r = run("identify --duration 40 --validation-duration 25 --warmup 5 --p 3 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(std::ifstream(out / "identification.json"));
  EXPECT_EQ(j["p"], 3);
  EXPECT_EQ(j["inputs"].size(), 8u);
  EXPECT_GE(j["fit_percent"]["a_com"].get<double>(), 90.0);
  for (const char* k : {"max", "rms", "fp"}) {
    const double m = j["table1"]["measured"][k], i = j["table1"]["identified"][k];
    EXPECT_NEAR(i / m, 1.0, 0.05) << k;
  }
  const auto model = nlohmann::json::parse(std::ifstream(out / "identified_model.json"));
  EXPECT_EQ(model["format"], "elevsim-identified-model-1");
  EXPECT_EQ(model["state_space"]["A"].size(), j["model_order"].get<size_t>());
  EXPECT_EQ(model["hankel_toeplitz"]["Xi"].size(), 3u * 4u);
}

// the paper's Fig. 4: every axis names its quantity and its unit, as the
// gnuplot script that draws it says
TEST(CliIdentify, Fig4AxesCarryTheirUnits) {
  const fs::path out = scratch("identify_fig4");
  ::setenv("ELEVSIM_PLOT_SCRIPTS", "1", 1);
  const Result r = run("identify --duration 20 --validation-duration 12 --warmup 2 --p 3 --out " + out.string());
  ::unsetenv("ELEVSIM_PLOT_SCRIPTS");
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(out / "fig4_acceleration.png.gp");
  ASSERT_TRUE(in) << "no script beside fig4_acceleration.png";
  const std::string gp((std::istreambuf_iterator<char>(in)), {});
  for (const char* label : {"set xlabel \"t (s)\"", "set ylabel \"a_com (m/s^2)\"", "set xlabel \"f (Hz)\"",
                            "set ylabel \"PSD of a_com ((m/s^2)^2/Hz)\""})
    EXPECT_NE(gp.find(label), std::string::npos) << label << " not in\n" << gp;
  EXPECT_NE(gp.find("light car's validation run"), std::string::npos) << gp;  // the title names the car
}

TEST(CliIdentify, GapOutputsGiveAModelTheAdaptiveLawTakes) {
  const fs::path out = scratch("identify_gaps");
  const Result r =
      run("identify --gap-outputs --order 12 --dt 0.002 --duration 20 --validation-duration 12 --warmup 2 "
          "--out " +
          out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto model = nlohmann::json::parse(std::ifstream(out / "identified_model.json"));
  const auto outputs = model["outputs"].get<std::vector<std::string>>();
  EXPECT_NE(std::find(outputs.begin(), outputs.end(), "gap4"), outputs.end());
  EXPECT_EQ(model["state_space"]["A"].size(), 12u);
  EXPECT_EQ(model["car_mass_kg"].get<double>(), 2000.0);
  const fs::path run_out = scratch("identify_gaps_run");
  const Result a = run("run --controller im-smc --adapt on --load heavy --duration 6 --warmup 1 --identified " +
                       (out / "identified_model.json").string() + " --out " + run_out.string());
  EXPECT_EQ(a.status, 0) << a.output;
}

TEST(CliIdentify, BadFlagsExitWithStatus2) {
  const fs::path out = scratch("identify_bad");
  const std::string o = " --out " + out.string();
  expect_usage_error("identify --amplitude 500" + o, "force limit", out);
  expect_usage_error("identify --p 1 --duration 20 --validation-duration 12 --warmup 2" + o, "--p must be at least",
                     out);
  expect_usage_error("identify --inputs v" + o, "--inputs", out);
  expect_usage_error("identify --dt 0.0025" + o, "--dt", out);
  expect_usage_error("identify --validation-seed 1" + o, "--validation-seed", out);
  expect_usage_error("identify --validation-duration 12 --warmup 10" + o, "--validation-duration", out);
}

TEST(CliCompare, EveryControllerOnTheSameRailWithTheOracleAlwaysIn) {
  const fs::path out = scratch("compare");
  const Result r = run("compare --load light --duration 14 --warmup 4 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("Table 3"), std::string::npos);
  const auto j = nlohmann::json::parse(std::ifstream(out / "comparison.json"));
  const std::vector<std::string> names = controllers_in(j);
  EXPECT_EQ(names, (std::vector<std::string>{"passive", "ga-lqr", "im-smc", "lqr-oracle"}));
  for (const auto& row : j["rows"]) {
    EXPECT_LE(row["force"]["max"].get<double>(), 300.0 + 1e-9);
    EXPECT_TRUE(row["ride_quality"].contains("floor"));
  }
  EXPECT_TRUE(j["rows"][3]["reference_only"].get<bool>());
  // every active controller does better than passive on this record
  for (const char* c : {"ga-lqr", "im-smc", "lqr-oracle"})
    EXPECT_GT(j["reduction_percent"]["light"][c]["acceleration"]["rms"].get<double>(), 50.0) << c;
  EXPECT_TRUE(fs::exists(out / "light_acceleration.png") || r.output.find("gnuplot not found") != std::string::npos);
  // the passive row equals elevsim run's metrics for the same car and rail
  const fs::path run_out = scratch("compare_run");
  ASSERT_EQ(run("run --duration 14 --warmup 4 --out " + run_out.string()).status, 0);
  const auto m = nlohmann::json::parse(std::ifstream(run_out / "metrics.json"));
  EXPECT_DOUBLE_EQ(j["rows"][0]["acceleration"]["rms"].get<double>(), m["acceleration"]["rms"].get<double>());
}

TEST(CliRun, AdaptiveImSmcFollowsALoadChange) {
  const fs::path out = scratch("adapt");
  const Result r =
      // ideal sensors: with the typical set's noise the mass estimate spreads by
      // about 20 % (docs/control.md, "Adaptation")
      run("run --controller im-smc --adapt on --sensors ideal --load-change 6 --duration 14 --warmup 2 --out " +
          out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream csv(out / "timeseries.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find(",m_c_estimate,I_c_estimate"), std::string::npos) << header;
  const auto m = nlohmann::json::parse(std::ifstream(out / "metrics.json"));
  EXPECT_EQ(m["load_change"]["car_mass_kg"].get<double>(), 3000.0);
  EXPECT_EQ(m["adaptation"]["model_car_mass_kg"].get<double>(), 2000.0);
  EXPECT_NEAR(m["adaptation"]["final_mass_estimate_kg"].get<double>(), 3000.0, 150.0);
  EXPECT_EQ(m["timeseries_units"]["m_c_estimate"], "kg");
  EXPECT_EQ(m["control"]["adapt"], "on");
  const auto model = nlohmann::json::parse(std::ifstream(out / "identified_model.json"));
  EXPECT_EQ(model["car_mass_kg"].get<double>(), 2000.0);  // the car the model describes, for reuse with --adapt
  // bad input: exit status 2, one message, nothing written
  const fs::path bad_out = scratch("adapt_bad");
  const std::string o = " --out " + bad_out.string();
  auto no_mass = model;
  no_mass.erase("car_mass_kg");
  const fs::path file = scratch("no_mass_model.json");
  std::ofstream(file) << no_mass.dump();
  expect_usage_error("run --controller im-smc --adapt on --identified " + file.string() + o, "car_mass_kg", bad_out);
  // a model no car has: every pole of A three times as far out (unstable), or subsample settings beyond dt
  auto unstable = model;
  for (auto& row : unstable["state_space"]["A"])
    for (auto& v : row) v = 3 * v.get<double>();
  const fs::path unstable_file = scratch("unstable_model.json");
  std::ofstream(unstable_file) << unstable.dump();
  expect_usage_error("run --controller im-smc --identified " + unstable_file.string() + o,
                     "state_space.A is unstable (spectral radius", bad_out);
  auto no_subsample = model;
  no_subsample["block_mean_subsample_s"] = 0;
  const fs::path subsample_file = scratch("subsample_model.json");
  std::ofstream(subsample_file) << no_subsample.dump();
  expect_usage_error("run --controller im-smc --identified " + subsample_file.string() + o, "block_mean_subsample_s",
                     bad_out);
  expect_usage_error("run --load-change 20 --duration 12" + o, "--load-change", bad_out);
  expect_usage_error("run --load-change 5 --mass 2500" + o, "--load-change", bad_out);
  expect_usage_error("run --adapt maybe" + o, "--adapt", bad_out);
  expect_usage_error("run --adapt on --controller lqg" + o,
                     "--adapt on is for im-smc, ga-smc, im-smc-no-switching, im-smc-no-reaching or im-smc-map: name "
                     "one with --controller",
                     bad_out);
  expect_usage_error("compare --controllers passive,lqg --adapt on" + o,
                     "--adapt on is for im-smc, ga-smc, im-smc-no-switching, im-smc-no-reaching or im-smc-map: name "
                     "one with --controllers",
                     bad_out);
  expect_usage_error("run --controller im-smc --adapt on --smc adapt_window=2.5" + o,
                     "--smc adapt_window=2.5: must be a whole number in 1..127 (ticks)", bad_out);
  expect_usage_error("run --controller im-smc --adapt on --smc adapt_passes=1e300" + o, "adapt_passes", bad_out);
}

TEST(CliCompare, RailMapVariantBesideImSmcOnOneIdentifiedModel) {
  const fs::path out = scratch("compare_map");
  const Result r =
      run("compare --load light --controllers im-smc,im-smc-map --duration 10 --warmup 2 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(std::ifstream(out / "comparison.json"));
  const std::vector<std::string> names = controllers_in(j);
  ASSERT_EQ(names, (std::vector<std::string>{"passive", "im-smc", "im-smc-map", "lqr-oracle"}));
  // it says it uses the map, and the comparison shows IM-SMC without it beside it
  EXPECT_NE(j["rows"][2]["sensors"].get<std::string>().find("rail map"), std::string::npos);
  EXPECT_EQ(j["rows"][1]["sensors"].get<std::string>().find("rail map"), std::string::npos);
  EXPECT_EQ(j["preparation"]["light"]["im-smc"], j["preparation"]["light"]["im-smc-map"]);
  EXPECT_DOUBLE_EQ(j["control"]["rail_map_shift_s"].get<double>(), 0.001);
  EXPECT_LT(j["rows"][2]["acceleration"]["rms"].get<double>(), j["rows"][1]["acceleration"]["rms"].get<double>());
  const std::string bad = out.string() + "_bad";
  expect_usage_error("compare --controllers im-smc-map --rail-map-error -1 --out " + bad, "--rail-map-error", bad);
  expect_usage_error("compare --controllers im-smc-map --rail-map-shift nan --out " + bad, "--rail-map-shift", bad);
  expect_usage_error("compare --controllers im-smc-map --rail-map-shift 5 --out " + bad, "--rail-map-shift", bad);
  expect_usage_error("compare --controllers im-smc-map --smc map_feedforward=1.5 --out " + bad, "map_feedforward", bad);
  expect_usage_error("compare --controllers im-smc --smc map_feedforward=0.5 --out " + bad,
                     "--smc map_feedforward is for im-smc-map: name one with --controllers", bad);
  expect_usage_error("run --controller im-smc --smc map_feedforward=0.5 --out " + bad,
                     "--smc map_feedforward is for im-smc-map: name one with --controller", bad);
}

TEST(CliRun, OnlineIdentificationWatchesTheRunInTheCallback) {
  const fs::path out = scratch("online_id");
  const Result r =
      // ideal sensors: the online identifier reads x_c'' as a_com + g theta, which an inclinometer cancels
      run("run --controller prbs --online-id on --sensors ideal --load-change 6 --duration 12 --warmup 2 --out " +
          out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("online identification: p 4"), std::string::npos) << r.output;
  const auto m = nlohmann::json::parse(std::ifstream(out / "metrics.json"));
  const auto& j = m["online_identification"];
  EXPECT_EQ(j["updates"], 12000 / 5 - 4);
  EXPECT_DOUBLE_EQ(j["sample_time_s"].get<double>(), 0.005);
  EXPECT_EQ(m["timeseries_units"]["rls_error_xddot_c"], "m/s^2");
  // an excitation experiment: the one-step error is a small part of what it predicts
  EXPECT_LT(j["prediction_error_rms"]["x_c_ddot_m_s2"].get<double>(),
            0.15 * j["engine_output_rms"]["x_c_ddot_m_s2"].get<double>());
  EXPECT_NE(m["controller_sensors"].get<std::string>().find("rail map"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "online_identification.png") || r.output.find("gnuplot not found") != std::string::npos);
  const std::string bad = out.string() + "_bad";
  expect_usage_error("run --controller prbs --online-id on --online-id-dt 0.0015 --out " + bad, "--online-id-dt", bad);
  expect_usage_error("run --controller prbs --online-id on --online-id-memory 0.004 --out " + bad, "--online-id-memory",
                     bad);
  expect_usage_error("run --online-id maybe --out " + bad, "--online-id", bad);
  expect_usage_error("run --online-id on --online-id-p 0 --out " + bad, "--online-id-p", bad);
  expect_usage_error("run --online-id on --online-id-dt 3e6 --online-id-memory 1e7 --out " + bad, "--online-id-dt",
                     bad);
  // a record too short for the indicators' window is refused before the online identification looks at it
  expect_usage_error("run --online-id on --duration 0.02 --warmup 0 --out " + bad, "--duration 0.02 s leave", bad);
  expect_usage_error("run --online-id-p 3 --out " + bad, "need --online-id on", bad);
}

TEST(CliCompare, SameSeedSameComparisonOtherSeedOther) {
  auto compare = [&](const std::string& name, int seed) {
    const fs::path out = scratch(name);
    const Result r = run("compare --load light --controllers passive,lqg --duration 8 --warmup 2 --seed " +
                         std::to_string(seed) + " --out " + out.string());
    EXPECT_EQ(r.status, 0) << r.output;
    return nlohmann::json::parse(std::ifstream(out / "comparison.json"));
  };
  const auto a = compare("compare_seed_a", 3), b = compare("compare_seed_b", 3), c = compare("compare_seed_c", 4);
  EXPECT_EQ(a["rows"], b["rows"]);
  EXPECT_EQ(a["reduction_percent"], b["reduction_percent"]);
  EXPECT_NE(a["rows"][1]["acceleration"]["rms"], c["rows"][1]["acceleration"]["rms"]);
}

TEST(CliCompare, BadFlagsExitWithStatus2) {
  const fs::path out = scratch("compare_bad");
  const std::string o = " --out " + out.string();
  expect_usage_error("compare --controllers passive,nosuch" + o, "unknown controller 'nosuch'", out);
  expect_usage_error("compare --load medium" + o, "--load", out);
  const fs::path bad = scratch("bad_model.json");
  std::ofstream(bad) << "{\"format\": \"elevsim-identified-model-1\", \"dt_s\": 0.005}";
  expect_usage_error("compare --load light --identified " + bad.string() + o, bad.string(), out);
  expect_usage_error("compare --identified " + bad.string() + o, "one car's model", out);
  expect_usage_error("run --controller im-smc --identified " + bad.string() + o, "state_space", out);
}

TEST(CliIdentify, FromRecordedDataHoldsOutTheEnd) {
  const fs::path rec = scratch("identify_record"), out = scratch("identify_data");
  ASSERT_EQ(run("run --controller prbs --duration 40 --sample-rate 500 --seed 3 --out " + rec.string()).status, 0);
  const std::string csv = (rec / "timeseries.csv").string();
  const Result r = run("identify --data " + csv +
                       " --inputs u1,u2,u3,u4,xr1,xr2,xr3,xr4 --outputs x_c,theta,a_com "
                       "--holdout 0.25 --out " +
                       out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(std::ifstream(out / "identification.json"));
  EXPECT_EQ(j["samples"], 15000);  // 75% of 20 000
  EXPECT_DOUBLE_EQ(j["dt_s"].get<double>(), 0.002);
  EXPECT_EQ(j["table1_column"], "a_com");
  EXPECT_GE(j["fit_percent"]["a_com"].get<double>(), 90.0);
  EXPECT_NEAR(j["table1"]["identified"]["rms"].get<double>() / j["table1"]["measured"]["rms"].get<double>(), 1.0, 0.05);
  // the same record with --sample-time instead of the time column, and with a --dt that equals its step
  for (const std::string time_base : {"--sample-time 0.002", "--dt 0.002 --time t"}) {
    const fs::path out2 = scratch("identify_data_dt");
    ASSERT_EQ(run("identify --data " + csv + " " + time_base +
                  " --inputs u1,u2,u3,u4,xr1,xr2,xr3,xr4 "
                  "--outputs x_c,theta,a_com --holdout 0.25 --out " +
                  out2.string())
                  .status,
              0)
        << time_base;
    const auto j2 = nlohmann::json::parse(std::ifstream(out2 / "identification.json"));
    EXPECT_EQ(j2["fit_percent"], j["fit_percent"]) << time_base;
  }
}

TEST(CliIdentify, BadRecordsExitWithStatus2) {
  const fs::path out = scratch("identify_data_bad");
  const std::string o = " --out " + out.string();
  const fs::path ok = scratch("rec_ok.csv"), gap = scratch("rec_gap.csv"), nan = scratch("rec_nan.csv"),
                 back = scratch("rec_back.csv"), same = scratch("rec_same.csv");
  {
    std::ofstream a(ok), b(gap), c(nan), d(back), e(same);
    for (std::ofstream* f : {&a, &b, &c, &d, &e}) *f << "t,u,y\n";
    for (int k = 0; k < 400; ++k) {
      a << k * 0.01 << "," << std::sin(k * 0.3) << "," << std::cos(k * 0.2) << "\n";
      b << (k < 200 ? k * 0.01 : k * 0.01 + 0.005) << "," << std::sin(k * 0.3) << ",0\n";
      c << k * 0.01 << "," << (k == 37 ? "nan" : "0.5") << ",1\n";
      d << (k == 300 ? 2.5 : k * 0.01) << ",0.5,1\n";
      e << (k == 300 ? 2.99 : k * 0.01) << ",0.5,1\n";
    }
  }
  expect_usage_error("identify --data " + ok.string() + " --inputs u --outputs z" + o, "no column 'z'", out);
  expect_usage_error("identify --data " + ok.string() + " --inputs u" + o, "--outputs", out);
  expect_usage_error("identify --data " + ok.string() + " --inputs u --outputs y --holdout 1.5" + o, "--holdout", out);
  expect_usage_error("identify --data " + ok.string() + " --inputs u --outputs y --time w" + o, "no column 'w'", out);
  expect_usage_error("identify --data " + gap.string() + " --inputs u --outputs y" + o, ":202: time column", out);
  expect_usage_error("identify --data " + nan.string() + " --inputs u --outputs y" + o, ":39", out);
  expect_usage_error("identify --data " + back.string() + " --inputs u --outputs y" + o,
                     back.string() + ":302: time column 't' does not increase strictly", out);
  expect_usage_error("identify --data " + same.string() + " --inputs u --outputs y" + o,
                     same.string() + ":302: time column 't' does not increase strictly", out);
  // --dt decimates the time column's 0.01 s: a non-multiple or a shorter one is refused
  expect_usage_error("identify --data " + ok.string() + " --inputs u --outputs y --dt 0.015" + o,
                     "--dt 0.015 s is not a whole multiple", out);
  expect_usage_error("identify --data " + ok.string() + " --inputs u --outputs y --dt 0.005" + o,
                     "--dt 0.005 s is shorter than the sample time", out);
  expect_usage_error("identify --data " + ok.string() + " --inputs u --outputs y --dt 0.02" + o,
                     "200 samples after decimation by 2 are too few", out);
  expect_usage_error("identify --data " + ok.string() + " --inputs u --outputs y --time t --sample-time 0.01" + o,
                     "--sample-time is for a record without a time column", out);
  expect_usage_error("identify --sample-time 0.01" + o, "--sample-time is for a record (--data)", out);
}

TEST(CliRender, OneSecondClipAndSnapshot) {
  // the video's folder does not exist yet: it is made, before its frames' folder beside the video
  const fs::path dir = scratch("render") / "clips";
  const Result r =
      run("render --duration 1 --start 0 --fps 30 --size 320x240 --snapshot 0.5 --out " + (dir / "c.mp4").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("exaggerated x"), std::string::npos);
  const elevsim::VideoInfo v = elevsim::probe_video(dir / "c.mp4", {10, 11});
  EXPECT_EQ(v.frames, 30);
  EXPECT_EQ(v.width, 320);
  EXPECT_EQ(v.height, 240);
  EXPECT_NEAR(v.duration_s, 1.0, 0.05);
  ASSERT_EQ(v.sample.size(), 2u);
  EXPECT_NE(v.sample[0].rgb, v.sample[1].rgb);  // the overlay clock and the car move
  const elevsim::RgbImage s = elevsim::read_png(dir / "c_frames" / "snapshot_0.500s.png");
  EXPECT_EQ(s.width, 320);
  EXPECT_EQ(s.height, 240);
}

TEST(CliRender, AStartLaterInTheRunShowsTheSameCarFromThere) {
  // --start 1: the run is simulated from 0, the video shows 1..2 s; a frame of
  // it is the frame of the whole video at the same time of the run
  const fs::path dir = scratch("render_start");
  fs::create_directories(dir);
  const std::string common =
      " --duration 2 --fps 30 --size 320x240 --exaggerate 200 --snapshot 1.5";  // --start 0 in "whole"
  const Result whole = run("render" + common + " --start 0 --out " + (dir / "whole.mp4").string());
  ASSERT_EQ(whole.status, 0) << whole.output;
  const Result later = run("render" + common + " --start 1 --out " + (dir / "later.mp4").string());
  ASSERT_EQ(later.status, 0) << later.output;
  EXPECT_EQ(elevsim::probe_video(dir / "whole.mp4", {}).frames, 60);
  EXPECT_EQ(elevsim::probe_video(dir / "later.mp4", {}).frames, 30);
  const elevsim::RgbImage a = elevsim::read_png(dir / "whole_frames" / "snapshot_1.500s.png");
  const elevsim::RgbImage b = elevsim::read_png(dir / "later_frames" / "snapshot_1.500s.png");
  EXPECT_EQ(a.rgb, b.rgb);
  const std::string o = " --out " + (dir / "bad.mp4").string();
  expect_usage_error("render --duration 2 --start 2" + o, "--start", dir / "bad.mp4");
  expect_usage_error("render --duration 2 --start 1.95 --fps 30" + o, "from --start 1.950000 s at --fps 30 gives fewer",
                     dir / "bad.mp4");
  expect_usage_error("render --duration 2 --start 1 --snapshot 0.5" + o, "--snapshot", dir / "bad.mp4");
}

TEST(CliRender, BadFlagsExitWithStatus2AndWriteNothing) {
  const fs::path dir = scratch("render_bad");
  fs::create_directories(dir);
  const std::string o = " --out " + (dir / "c.mp4").string();
  expect_usage_error("render --size 321x240" + o, "--size", dir / "c.mp4");
  expect_usage_error("render --size big" + o, "--size", dir / "c.mp4");
  expect_usage_error("render --compare passive" + o, "--compare", dir / "c.mp4");
  expect_usage_error("render --compare passive,nosuch" + o, "nosuch", dir / "c.mp4");
  expect_usage_error("render --duration 12 --snapshot 13" + o, "--snapshot", dir / "c.mp4");
  expect_usage_error("render --exaggerate -2" + o, "--exaggerate", dir / "c.mp4");
  expect_usage_error("render --out " + (dir / "c.avi").string(), ".mp4", dir / "c.avi");
  EXPECT_FALSE(fs::exists(dir / "c_frames"));
}

std::string slurp(const fs::path& p) { return elevsim::cli::read_file(p); }

TEST(CliSweep, SameResultsWithOneOrTwoJobsAndAfterResume) {
  const std::string smoke = std::string(ELEVSIM_SOURCE_DIR) + "/models/sweeps/smoke.toml";
  const fs::path a = scratch("sweep_a"), b = scratch("sweep_b");
  ASSERT_EQ(run("sweep " + smoke + " --jobs 1 --out " + a.string()).status, 0);
  const Result rb = run("sweep " + smoke + " --jobs 2 --plot acceleration_rms_m_s2:seed --out " + b.string());
  ASSERT_EQ(rb.status, 0) << rb.output;
  const std::string table = slurp(a / "results.csv");
  EXPECT_EQ(table, slurp(b / "results.csv"));
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 13);  // header + 12 cases
  // a stopped sweep: keep half of the journal, lose the table; --resume finishes it
  std::vector<std::string> lines;
  {
    std::ifstream in(a / "journal.tsv");
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  ASSERT_EQ(lines.size(), 12u);
  {
    std::ofstream out(a / "journal.tsv");
    for (size_t i = 0; i < 6; ++i) out << lines[i] << "\n";
    out << lines[6].substr(0, 5);  // a line cut by the kill
  }
  fs::remove(a / "results.csv");
  expect_usage_error("sweep " + smoke + " --out " + a.string(), "--resume", a / "results.csv");
  const Result r = run("sweep " + smoke + " --resume --out " + a.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("6 done before"), std::string::npos) << r.output;
  EXPECT_EQ(slurp(a / "results.csv"), table);
}

TEST(CliSweep, AdaptOnIsSweptForImSmcAlone) {
  const fs::path spec = scratch("adapt.toml"), out = scratch("sweep_adapt");
  std::ofstream(spec) << "[sweep]\nduration_s = 12\n[grid]\ncontroller = [\"passive\", \"im-smc\"]\n"
                         "adapt = [\"off\", \"on\"]\n";
  const Result r = run("sweep " + spec.string() + " --dry-run --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("3 cases"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" im-smc 0 0.005 on 1 12 on"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(" passive 0 0.005 on 1 12 on"), std::string::npos) << r.output;
}

TEST(CliSweep, FailedCasesAreRecordedAndCounted) {
  const fs::path dir = scratch("sweep_fail"), spec = scratch("sweep_fail.toml");
  // the second car too light for the timestep: it fails when it runs (an unknown rail is refused on reading)
  std::ofstream(spec) << "[sweep]\nduration_s = 3\nwarmup_s = 1\n[grid]\nmass_kg = [2000.0, 1e-9]\n";
  const Result r = run("sweep " + spec.string() + " --keep-timeseries --out " + dir.string());
  EXPECT_EQ(r.status, 101) << r.output;                             // 100 + one failed case
  EXPECT_TRUE(fs::exists(dir / "cases" / "0" / "timeseries.csv"));  // the case that ran keeps its files
  EXPECT_TRUE(fs::exists(dir / "cases" / "0" / "metrics.json"));
  EXPECT_FALSE(fs::exists(dir / "cases" / "1"));
  const std::string table = slurp(dir / "results.csv");
  EXPECT_NE(table.find(",ok,"), std::string::npos);
  EXPECT_NE(table.find(",failed,"), std::string::npos);
  EXPECT_NE(table.find("timestep"), std::string::npos);  // the failure's cause
}

TEST(CliSweep, BadSweepFilesNameTheKeyAndLine) {
  const fs::path out = scratch("sweep_bad");
  auto bad = [&](const std::string& text, const std::string& fragment) {
    const fs::path f = scratch("bad.toml");
    std::ofstream(f) << text;
    expect_usage_error("sweep " + f.string() + " --out " + out.string(), fragment, out);
  };
  bad("[grid]\nload = [\"light\"]\nspeeed_mps = [4.0]\n", ":3: unknown key grid.speeed_mps");
  bad("[grid]\nseed = 3\n", ":2: grid.seed must be a list");
  bad("[grid]\ncontroller = []\n", ":2: grid.controller is empty");
  bad("[grid]\ncontroller = [\"passive\", \"fuzzy\"]\n", "unknown controller 'fuzzy'");
  bad("[grid]\nspeed_mps = [\"fast\"]\n", "grid.speed_mps holds numbers");
  bad("[grid]\ncontroller = [\"im-smc\"]\nadapt = [\"on\", \"maybe\"]\n", ":3: grid.adapt: 'maybe' is not on or off");
  bad("[sweep]\nduration = 3\n[grid]\n", ":2: unknown key sweep.duration");
  bad("[grid\n", ":1:");
  bad("[sweep]\n", "no [grid] table");
  // every case checked when the file is read, not when it runs
  bad("[grid]\nrail = [\"white\", \"nosuch\"]\n", ":2: grid.rail: 'nosuch'");
  bad("[grid]\nrail = [\"white+\"]\n", "an empty term");
  bad("[grid]\nmass_kg = [inf]\n", ":2: grid.mass_kg: masses must be positive and finite");
  bad("[sweep]\nduration_s = 1.5\nwarmup_s = 1\n[grid]\n", "the indicators need at least 1 s");
  bad("[grid]\ncontroller = [\"passive\"]\nadapt = [\"on\"]\n", "gives no case");
}

TEST(CliSweep, TwoShardsMergedEqualTheUnshardedTable) {
  const std::string smoke = std::string(ELEVSIM_SOURCE_DIR) + "/models/sweeps/smoke.toml";
  const fs::path whole = scratch("sweep_whole"), s0 = scratch("sweep_s0"), s1 = scratch("sweep_s1"),
                 merged = scratch("sweep_merged");
  ASSERT_EQ(run("sweep " + smoke + " --out " + whole.string()).status, 0);
  ASSERT_EQ(run("sweep " + smoke + " --shard 0/2 --out " + s0.string()).status, 0);
  ASSERT_EQ(run("sweep " + smoke + " --shard 1/2 --out " + s1.string()).status, 0);
  const std::string t0 = slurp(s0 / "results.csv");
  EXPECT_EQ(std::count(t0.begin(), t0.end(), '\n'), 7);  // header + cases 0, 2, ..., 10
  fs::create_directories(merged);
  expect_usage_error("sweep-merge " + smoke + " " + s0.string() + " --out " + merged.string(), "in no shard",
                     merged / "results.csv");
  ASSERT_EQ(run("sweep-merge " + smoke + " " + s0.string() + " " + s1.string() + " --out " + merged.string()).status,
            0);
  EXPECT_EQ(slurp(merged / "results.csv"), slurp(whole / "results.csv"));
  const fs::path s2 = scratch("sweep_s2");
  fs::create_directories(s2);
  expect_usage_error("sweep " + smoke + " --shard 2/2 --out " + s2.string(), "--shard", s2 / "results.csv");
}

TEST(CliSweep, TwoMpiRanksGiveTheUnshardedTable) {
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) GTEST_SKIP() << "mpirun not installed";
  const std::string smoke = std::string(ELEVSIM_SOURCE_DIR) + "/models/sweeps/smoke.toml";
  const fs::path whole = scratch("sweep_mpi_whole"), ranks = scratch("sweep_mpi");
  ASSERT_EQ(run("sweep " + smoke + " --out " + whole.string()).status, 0);
  // root may run mpirun here (CI machines run as root); two ranks on one machine
  const std::string cmd = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np 2 " +
                          std::string(ELEVSIM_BIN) + " sweep " + smoke + " --jobs 1 --out " + ranks.string() +
                          " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(slurp(ranks / "results.csv"), slurp(whole / "results.csv"));
}

}  // namespace
