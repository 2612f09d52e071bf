// Whole trips through the case pipeline: `--trip` on run, compare, benchmark
// and sweep, the record's length from the trip, and `elevsim trip` on the
// same path.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analysis/csv_table.h"
#include "plugin/trip_profile.h"
#include "tests/cli_process.h"

namespace elevsim {
namespace {

namespace fs = std::filesystem;
using cli::read_file;
using cli::Result;
using cli::run;
using cli::scratch;

// 20 m at 2 m/s, 1 m/s^2, 2 m/s^3 with 0.5 s at each landing: it cruises, and
// T = H/V + V/A + A/J = 10 + 2 + 0.5 = 12.5 s (docs/trips.md)
const std::string kTrip = "height=20,speed=2,acceleration=1,jerk=2,dwell=0.5";
constexpr double kMotion_s = 20.0 / 2 + 2.0 / 1 + 1.0 / 2, kDwell_s = 0.5;

std::vector<double> column(const std::string& csv, const std::string& name) {
  std::istringstream in(csv);
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> names;
  std::stringstream hs(header);
  for (std::string n; std::getline(hs, n, ',');) names.push_back(n);
  const size_t k = std::find(names.begin(), names.end(), name) - names.begin();
  EXPECT_LT(k, names.size()) << name << " not in " << header;
  std::vector<double> v;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string f;
    for (size_t i = 0; i <= k && std::getline(ls, f, ','); ++i) {
    }
    v.push_back(std::stod(f));
  }
  return v;
}

TEST(TripPipeline, RunWithATripGivesTheTripCommandsRecordAndLastsTheTrip) {
  const fs::path a = scratch("trip_cmd"), b = scratch("run_trip");
  const Result rt = run("trip --trip " + kTrip + " --out " + a.string());
  ASSERT_EQ(rt.status, 0) << rt.output;
  const Result rr = run("run --trip " + kTrip + " --out " + b.string());
  ASSERT_EQ(rr.status, 0) << rr.output;
  const std::string csv = read_file(b / "timeseries.csv");
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv, read_file(a / "timeseries.csv"));  // the same shaft, controller, noise and record, byte for byte

  // the record lasts the trip: its dwells and T from the closed form; the car
  // goes from the bottom landing to the top at the rated speed
  const auto t = column(csv, "t"), z = column(csv, "z"), v = column(csv, "v_z"), acc = column(csv, "a_z");
  EXPECT_NEAR(t.back(), 2 * kDwell_s + kMotion_s, 1.5e-3);
  EXPECT_EQ(t.size(), static_cast<size_t>(std::lround((2 * kDwell_s + kMotion_s) * 1000)));  // [0, T) at 1 kHz
  EXPECT_NEAR(z.front(), 0, 1e-12);
  EXPECT_NEAR(z.back(), 20, 1e-9);
  EXPECT_NEAR(*std::max_element(v.begin(), v.end()), 2, 1e-9);
  EXPECT_NEAR(*std::max_element(acc.begin(), acc.end()), 1, 1e-9);
  const auto m = nlohmann::json::parse(read_file(b / "metrics.json"));
  EXPECT_NEAR(m["window_s"][0].get<double>(), kDwell_s, 1e-12);  // the indicators start with the motion
  EXPECT_NEAR(m["trip"]["trip_time_s"].get<double>(), kMotion_s, 1e-9);
  EXPECT_EQ(m["timeseries_units"]["v_z"], "m/s");
  EXPECT_EQ(m["timeseries_units"]["a_z"], "m/s^2");
  EXPECT_FALSE(m.contains("speed_mps"));
}

TEST(TripPipeline, ADownTripRunsFromTheTopLandingToTheBottom) {
  const fs::path out = scratch("run_down");
  const Result r = run("run --trip height=6,speed=2,acceleration=1,jerk=2,direction=down --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string csv = read_file(out / "timeseries.csv");
  const auto z = column(csv, "z"), v = column(csv, "v_z");
  EXPECT_NEAR(z.front(), 6, 1e-12);
  EXPECT_NEAR(z.back(), 0, 1e-9);
  EXPECT_LT(*std::min_element(v.begin(), v.end()), -1.0);
}

TEST(TripPipeline, BadTripFlagsExitTwoNamingTheKeyOrFlagAndWriteNothing) {
  const struct {
    std::string args, message;
  } cases[] = {
      {"run --trip height=20,speed=2,acceleration=1", "--trip: needs jerk=VALUE (m/s^3)"},
      {"run --trip height=20,speed=2,acceleration=1,jerk=-1", "jerk=-1 must be positive (m/s^3)"},
      {"run --trip height=20,speed=2,acceleration=1,jerk=2,direction=sideways", "direction"},
      {"run --trip " + kTrip + " --duration 5", "--duration does not combine with --trip"},
      {"run --trip " + kTrip + " --warmup 1", "--warmup does not combine with --trip"},
      {"run --trip " + kTrip + " --speed 3", "--speed does not combine with --trip"},
      {"run --trip " + kTrip + " --rail white", "--rail white"},
      {"compare --trip height=20,speed=x,acceleration=1,jerk=2", "--trip: speed=x is not a number (m/s)"},
      {"benchmark --trip " + kTrip + " --duration 5", "--duration does not combine with --trip"},
  };
  for (const auto& c : cases) {
    const fs::path out = scratch("bad_trip");
    const Result r = run(c.args + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
}

TEST(TripPipeline, CompareAndBenchmarkTakeTheTripsRecordAndWindow) {
  const std::string trip = "height=6,speed=2,acceleration=1,jerk=2";
  const double T = TripProfile(parse_trip_spec(trip)).duration_s();
  const fs::path c = scratch("compare_trip"), b = scratch("benchmark_trip");
  const Result rc = run("compare --load light --controllers passive --trip " + trip + " --out " + c.string());
  ASSERT_EQ(rc.status, 0) << rc.output;
  const auto jc = nlohmann::json::parse(read_file(c / "comparison.json"));
  EXPECT_NEAR(jc["duration_s"].get<double>(), T, 1e-12);
  EXPECT_EQ(jc["window_s"], nlohmann::json({0.0, T}));
  EXPECT_EQ(jc["rail"], "psd+joints:kink_mean=2e-4");  // the shaft's default
  EXPECT_EQ(jc["trip"]["height_m"], 6);
  const Result rb =
      run("benchmark --load light --controllers passive --seeds 1-2 --trip " + trip + " --out " + b.string());
  ASSERT_EQ(rb.status, 0) << rb.output;
  const auto jb = nlohmann::json::parse(read_file(b / "benchmark.json"));
  EXPECT_NE(jb.dump().find("\"trip\""), std::string::npos);
  EXPECT_NE(jb.dump().find("\"rated_speed_mps\":2.0"), std::string::npos) << jb.dump();
}

TEST(TripPipeline, SweepVariesTheTripsSpeedAccelerationAndJerk) {
  const fs::path spec = scratch("trip_sweep.toml"), out = scratch("trip_sweep");
  std::ofstream(spec) << "[sweep]\ntrip = \"height=30,speed=2,acceleration=1,jerk=2,dwell=1\"\n[grid]\n"
                         "trip_speed_mps = [2.0, 3.0]\ntrip_acceleration_mps2 = [0.5, 1.0]\ntrip_jerk_mps3 = [1.0]\n";
  const Result r = run("sweep " + spec.string() + " --dry-run --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("4 cases"), std::string::npos) << r.output;
  // each case's record: 2 dwells + H/V + V/A + A/J (every one cruises)
  for (double v : {2.0, 3.0})
    for (double a : {0.5, 1.0}) {
      char duration[64];
      std::snprintf(duration, sizeof duration, " %.12g ", 2 + 30 / v + v / a + a / 1.0);
      EXPECT_NE(r.output.find(duration), std::string::npos) << duration << "\n" << r.output;
    }
  const fs::path bad = scratch("trip_sweep_bad.toml");
  std::ofstream(bad) << "[grid]\ntrip_speed_mps = [2.0]\n";
  const Result rb = run("sweep " + bad.string() + " --dry-run --out " + out.string());
  EXPECT_EQ(rb.status, 2) << rb.output;
  EXPECT_NE(rb.output.find("grid.trip_speed_mps varies a trip"), std::string::npos) << rb.output;
  std::ofstream(bad) << "[sweep]\ntrip = \"height=30,speed=2,acceleration=1,jerk=2\"\n[grid]\n"
                        "trip_jerk_mps3 = [0.0]\n";
  const Result rj = run("sweep " + bad.string() + " --dry-run --out " + out.string());
  EXPECT_EQ(rj.status, 2) << rj.output;
  EXPECT_NE(rj.output.find("jerk"), std::string::npos) << rj.output;
}

}  // namespace
}  // namespace elevsim
