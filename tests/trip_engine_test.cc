// Whole trips on the engine: the height-driven rail played into MuJoCo, the
// joint line at v / L, and `elevsim trip` end to end.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "analysis/trip_report.h"
#include "cases/case_pipeline.h"
#include "controllers/laws/passive_controller.h"
#include "plugin/engine_simulation.h"
#include "plugin/learned_rail_map.h"
#include "plugin/shaft_rails.h"
#include "tests/cli_process.h"
#include "tests/mujoco_fixture.h"
#include "tests/scratch.h"
#include "tests/test_trips.h"

namespace elevsim {
namespace {

namespace fs = std::filesystem;

TripSpec trip_spec(double H, double V, double dwell = 0) { return test::trip_spec(H, V, TripDirection::up, dwell); }

Table simulate_trip(const EngineModel& e, const HeightDrivenRail& rail) {
  PassiveController passive;
  SimulationOptions o;
  o.duration_s = rail.trip().duration_s();
  o.host.noise.on = false;
  return simulate_engine(e, &passive, rail, o);
}

ENGINE_TEST(Trip, TwentyMetreTripRunsEndToEndWithTheRailReadAtEachRollersHeight) {
  const EngineModel e = EngineModel::load("", {"light"});
  const auto rail = make_trip_rail("psd+joints", trip_spec(20, 10), e.parameters().h, 2);
  const Table ts = simulate_trip(e, *rail);
  const auto& t = ts.column("t");
  ASSERT_GT(t.size(), 5000u);
  EXPECT_NEAR(t.back(), rail->trip().duration_s(), 2e-3);
  // the engine's rail columns are the shaft read at each roller's height z(t) + h_i
  double x, slope, seen = 0;
  for (size_t k = 0; k < t.size(); k += 97) {
    const TripState s = rail->trip().at(t[k]);
    for (int i = 0; i < 4; ++i) {
      rail->rails().at(i < 2 ? 0 : 1, s.z + e.parameters().h[i], x, slope);
      EXPECT_NEAR(ts.column("xr" + std::to_string(i + 1))[k], x, 1e-12);
      EXPECT_NEAR(ts.column("vr" + std::to_string(i + 1))[k], slope * s.v, 1e-12);
      seen = std::max(seen, std::abs(x));
    }
    EXPECT_TRUE(std::isfinite(ts.column("a_floor")[k]));
  }
  EXPECT_GT(seen, 1e-5);
  // a 20 m trip at V = 10 m/s never cruises: the constant-speed region is empty and not measured
  Table with = ts;
  add_trip_columns(with, rail->trip());
  const TripProfile& p = rail->trip();
  const auto r = trip_ride_report(
      with, {p.motion_start_s(), p.motion_end_s(), p.cruise_start_s(), p.cruise_end_s(), p.peak_speed_mps()}, {});
  EXPECT_TRUE(r["whole_motion"]["measured"].get<bool>());
  EXPECT_GT(r["whole_motion"]["max_pk_pk"].get<double>(), 0);
  EXPECT_FALSE(r["constant_speed"]["measured"].get<bool>());
}

ENGINE_TEST(Trip, JointsEveryFiveMetresAtTenMetresPerSecondGiveTheTwoHertzLineAndItsHarmonic) {
  const EngineModel e = EngineModel::load("", {"light"});
  // the rail faded in over a 5 s dwell: the car starts at rest on it
  const auto rail = make_trip_rail("joints:length=5,kink_mean=2e-4", trip_spec(400, 10, 5), e.parameters().h, 1);
  const Table ts = simulate_trip(e, *rail);
  const TripProfile& p = rail->trip();
  ASSERT_NEAR(p.cruise_end_s() - p.cruise_start_s(), 400.0 / 10 - 10 - 1 / 1.5, 1e-9);
  // the lines measured in the floor acceleration over the constant-speed region
  const auto lines = joint_lines(ts.column("a_floor"), 1000, p.cruise_start_s(), p.cruise_end_s(), 10, 5, 2);
  ASSERT_EQ(lines.size(), 2u);
  const double df = 1000.0 / 8192;
  for (const JointLine& l : lines) EXPECT_NEAR(l.peak_hz, 2.0 * l.harmonic, df) << "harmonic " << l.harmonic;
  // the line stands far above its neighbourhood; the harmonic (1/4 of the
  // fundamental's amplitude in the rail, less after the car) clearly too
  EXPECT_GT(lines[0].peak_psd, 50 * lines[0].background_psd);
  EXPECT_GT(lines[1].peak_psd, 3 * lines[1].background_psd);
  // without the common kink the joints are pulses of random sign: no line
  const auto random = make_trip_rail("joints:length=5", trip_spec(400, 10, 5), e.parameters().h, 1);
  const Table tr = simulate_trip(e, *random);
  const auto none = joint_lines(tr.column("a_floor"), 1000, p.cruise_start_s(), p.cruise_end_s(), 10, 5, 1);
  EXPECT_LT(none[0].peak_psd, 0.1 * lines[0].peak_psd);
}

ENGINE_TEST(Trip, RailMapLearnedFromTheCarsMeasurementsMatchesTheShaftWithinAFewPercent) {
  const EngineModel e = EngineModel::load("", {"light"});
  TripSpec spec = trip_spec(100, 10, 3);
  const auto rail = make_trip_rail("psd+joints:kink_mean=2e-4", spec, e.parameters().h, 4);
  Table ts = simulate_trip(e, *rail);
  std::vector<double> z, v;
  for (double t : ts.column("t")) z.push_back(rail->trip().at(t).z), v.push_back(rail->trip().at(t).v);
  ts.add("z", z);
  ts.add("v_z", v);
  // learned from gaps, tilt, the accelerometer and the forces; the truth only compared
  const RailMapEstimate learned = learn_rail_map(ts, e.parameters());
  const auto err = rail_map_error(learned, rail->rails());
  EXPECT_LT(err["heights_m"][0].get<double>(), 0.0);    // from the bottom rollers at the bottom landing
  EXPECT_GT(err["heights_m"][1].get<double>(), 100.0);  // to the top rollers at the top
  for (const char* side : {"left", "right"}) {
    ASSERT_EQ(err[side].size(), 4u);
    EXPECT_LT(err[side][1]["relative_error"].get<double>(), 0.02) << side << " 1-5 m";
    EXPECT_LT(err[side][3]["relative_error"].get<double>(), 0.03) << side << " 0.2-20 m";
    EXPECT_GT(err[side][3]["rail_rms_m"].get<double>(), 5e-5) << side;
  }
}

using cli::Result;
using cli::run;
using cli::scratch;

TEST(TripCli, ShortTripWritesTheRecordAndTheReport) {
  const fs::path out = scratch("short");
  const Result r =
      run("trip --trip height=20,speed=10,acceleration=1,jerk=1.5,direction=down,dwell=1 --learn-map "
          "--out " +
          out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream csv(out / "timeseries.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find(",z,v_z,a_z"), std::string::npos) << header;
  const auto j = nlohmann::json::parse(std::ifstream(out / "trip.json"));
  EXPECT_EQ(j["trip"]["direction"], "down");
  EXPECT_DOUBLE_EQ(j["trip"]["start_height_m"].get<double>(), 20);
  EXPECT_NEAR(j["trip"]["motion_s"][0].get<double>(), 1, 1e-12);
  EXPECT_FALSE(j["trip"]["reaches_rated_speed"].get<bool>());
  EXPECT_TRUE(j["ride"]["whole_motion"]["measured"].get<bool>());
  EXPECT_TRUE(j["ride"]["whole_motion"]["assessment"].contains("max_pk_pk_ok"));
  EXPECT_TRUE(fs::exists(out / "metrics.json"));
  EXPECT_TRUE(fs::exists(out / "rail_map_learned.csv"));
  EXPECT_EQ(j["learned_map"]["left"].size(), 4u);
  // then the trip back up with im-smc-map on the learned map
  const auto& next = j["learned_map"]["next_trip"];
  EXPECT_EQ(next["controller"], "im-smc-map");
  EXPECT_EQ(next["direction"], "up");
  EXPECT_TRUE(next["ride"]["whole_motion"]["measured"].get<bool>());
  EXPECT_GT(next["acceleration"]["rms"].get<double>(), 0);
  EXPECT_NE(r.output.find("whole_motion"), std::string::npos) << r.output;
  fs::remove_all(out);
}

TEST(TripCli, BadTripOrRailExitsTwoNamingTheKeyAndWritesNothing) {
  const struct {
    std::string args, message;
  } cases[] = {
      {"--trip height=20,speed=10,acceleration=1", "--trip: needs jerk=VALUE (m/s^3)"},
      {"--trip height=20,speed=fast,acceleration=1,jerk=1", "--trip: speed=fast is not a number (m/s)"},
      {"--trip height=20,speed=10,acceleration=0,jerk=1", "acceleration=0 must be positive (m/s^2)"},
      {"--trip height=20,speed=10,acceleration=1,jerk=1 --rail white", "--rail white"},
      {"--trip height=20,speed=10,acceleration=1,jerk=1 --rail joints:length=x", "is not a number"},
  };
  for (const auto& c : cases) {
    const fs::path out = scratch("bad");
    const Result r = run("trip " + c.args + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
}

}  // namespace
}  // namespace elevsim
