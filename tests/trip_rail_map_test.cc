// im-smc-map on a trip with a map of its own (RailMapOptions::source): a map
// of the shaft registered by height, as a map learned on an earlier trip is.
#include <gtest/gtest.h>

#include <cmath>

#include "controllers/laws/im_smc_controller.h"
#include "plugin/controller_host.h"
#include "plugin/engine_simulation.h"
#include "plugin/learned_rail_map.h"
#include "plugin/shaft_rails.h"
#include "tests/analytic_identified.h"
#include "tests/mujoco_fixture.h"
#include "tests/test_models.h"
#include "tests/test_trips.h"

namespace elevsim {
namespace {

TripSpec down_trip(double H) { return test::trip_spec(H, 4, TripDirection::down, 1); }

// the shaft's true rails sampled on a grid of ds over every roller height, as
// if a trip had learned them without error
RailMapEstimate sampled(const ShaftRails& shaft, double ds) {
  RailMapEstimate e;
  e.ds = ds;
  e.s0 = -2.0;
  const size_t n = static_cast<size_t>((shaft.height_m() + 4.5) / ds);
  for (int r = 0; r < 2; ++r)
    for (size_t k = 0; k < n; ++k) {
      double x, slope;
      shaft.at(r, e.s0 + k * ds, x, slope);
      e.rail[r].push_back(x);
    }
  return e;
}

// remembers the map the host gives it and commands nothing
class MapRecorder final : public Controller {
 public:
  std::string name() const override { return "map-recorder"; }
  std::string sensors_used() const override { return "rail map"; }
  bool uses_rail_map() const override { return true; }
  void reset() override { seen.clear(); }
  void compute(const Measurement& y, Forces& u) override {
    seen.push_back(y);
    u.fill(0);
  }
  std::vector<Measurement> seen;
};

ENGINE_TEST(TripRailMap, APerfectLearnedMapIsTheTrueRailAtTheRollerHeights) {
  const EngineModel e = EngineModel::load("");
  const auto rail = make_trip_rail("psd+joints:kink_mean=2e-4", down_trip(12), e.parameters().h, 3);
  const HeightDrivenRail map(learned_shaft_rails(sampled(rail->rails(), 0.001), rail->rails()), rail->trip());
  MapRecorder c;
  SimulationOptions o;
  o.duration_s = rail->trip().duration_s();
  o.host.noise.on = false;
  o.host.rail_map = {0, 0, 1, &map};  // no registration error, no error of its own
  simulate_engine(e, &c, *rail, o);
  ASSERT_GT(c.seen.size(), 5000u);
  double dx2 = 0, x2 = 0, dv2 = 0, v2 = 0;
  RailSample truth;
  for (const Measurement& y : c.seen) {
    rail->at(y.t, truth);
    for (int i = 0; i < 4; ++i) {
      dx2 += std::pow(y.rail_map[i] - truth.x[i], 2), x2 += truth.x[i] * truth.x[i];
      dv2 += std::pow(y.rail_map[4 + i] - truth.v[i], 2), v2 += truth.v[i] * truth.v[i];
    }
  }
  // a cubic Hermite through 1 mm samples, slopes by three-point differences, of
  // rails whose shortest waves are 0.2 m long (k h = 2 pi 0.001 / 0.2): the
  // slope within (k h)^2 / 6 ~ 2e-4 of the wave's, the value within ~1e-6; a map
  // registered 1 cm off would be ~10x the value's bound off
  EXPECT_LT(std::sqrt(dx2 / x2), 1e-4);
  EXPECT_LT(std::sqrt(dv2 / v2), 1e-2);
  EXPECT_GT(std::sqrt(x2 / (4.0 * c.seen.size())), 5e-5);  // a rail to be read
}

ENGINE_TEST(TripRailMap, TheMapSourceIsReadAndAWrongMapChangesImSmcMapsCommand) {
  const EngineModel e = EngineModel::load("");
  const CarParameters& p = e.parameters();
  const auto rail = make_trip_rail("psd+joints:kink_mean=2e-4", down_trip(30), p.h, 3);
  const auto other = make_trip_rail("psd+joints:kink_mean=2e-4", down_trip(30), p.h, 4);  // another shaft
  const HeightDrivenRail right(learned_shaft_rails(sampled(rail->rails(), 0.01), rail->rails()), rail->trip());
  const HeightDrivenRail wrong(learned_shaft_rails(sampled(other->rails(), 0.01), rail->rails()), rail->trip());
  auto simulate = [&](const RailExcitation* map) {
    ImSmcOptions so;
    so.block_mean_outputs = false;  // the analytic model's outputs are point samples
    so.rail_map = true;
    ImSmcController c(test::analytic_as_identified(p, 0.002), test::kOutputs, p, 1e-3, 0.005, NoiseModel{}, so);
    SimulationOptions o;
    o.duration_s = rail->trip().duration_s();
    o.host.rail_map = {0, 0, 1, map};
    return simulate_engine(e, &c, *rail, o);
  };
  const Table with_right = simulate(&right), with_wrong = simulate(&wrong), played = simulate(nullptr);
  const double from = rail->trip().motion_start_s(), to = rail->trip().motion_end_s();
  double du = 0;
  for (size_t k = 0; k < with_right.column("u1").size(); ++k)
    du = std::max(du, std::abs(with_right.column("u1")[k] - with_wrong.column("u1")[k]));
  EXPECT_GT(du, 10.0);  // N: the command follows the map it is given
  const double a_right = test::rms_between(with_right, "a_com", from, to);
  const double a_wrong = test::rms_between(with_wrong, "a_com", from, to);
  const double a_played = test::rms_between(played, "a_com", from, to);
  std::printf("a_com rms over the motion: %.5f right map, %.5f played rail, %.5f another shaft's map\n", a_right,
              a_played, a_wrong);
  EXPECT_LT(a_right, a_wrong);                      // another shaft's map is no help
  EXPECT_NEAR(a_right, a_played, 0.05 * a_played);  // a 1 cm map of the shaft is about the rail itself
}

}  // namespace
}  // namespace elevsim
