// Equal effort (cases/benchmark/benchmark_effort.h): the sweep's scales and row names,
// each law's effort knob as the registry applies it (the same law as one
// designed with the scaled weight by hand; skyhook's force exactly k times),
// the interpolation at the matched force against closed-form curves, the
// summary on synthetic cases whose curves are known, and elevsim benchmark
// --effort-sweep on the engine (the curves' force rises with the knob, the
// law's own row is its curve's k = 1 point) with its bad flags refused.
#include "cases/benchmark/benchmark_effort.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "cases/benchmark/benchmark_output.h"
#include "cases/benchmark/benchmark_population.h"
#include "controllers/controller_registry.h"
#include "controllers/laws/hinf_controller.h"
#include "controllers/laws/im_smc_controller.h"
#include "controllers/model/design_basis.h"
#include "tests/analytic_identified.h"
#include "tests/cli_process.h"
#include "tests/mujoco_fixture.h"
#include "tests/test_parameters.h"

namespace elevsim {
namespace {

namespace fs = std::filesystem;

TEST(EffortSweep, ScalesAreGeometricFromTheLeastToTheGreatest) {
  const std::vector<double> k = effort_scales(7);
  ASSERT_EQ(k.size(), 7u);
  EXPECT_DOUBLE_EQ(k.front(), kEffortScaleMin);
  EXPECT_DOUBLE_EQ(k.back(), kEffortScaleMax);
  EXPECT_DOUBLE_EQ(k[3], 1.0);  // an odd count holds the law as designed
  for (size_t i = 1; i < k.size(); ++i) EXPECT_NEAR(k[i] / k[i - 1], 2.0, 2e-3) << i;  // 1/8..8 in 6 doublings
  EXPECT_THROW(effort_scales(1), std::invalid_argument);
}

TEST(EffortSweep, RowsNameTheirLawAndScale) {
  const std::string row = effort_row("ga-lqr", 0.354);
  EXPECT_EQ(row, "ga-lqr@effort=0.354");
  EXPECT_TRUE(is_effort_row(row));
  EXPECT_DOUBLE_EQ(effort_scale_of(row), 0.354);
  EXPECT_EQ(registry_name(row), "ga-lqr");
  EXPECT_FALSE(is_effort_row("ga-lqr@nominal"));
  EXPECT_DOUBLE_EQ(effort_scale_of("ga-lqr"), 1.0);
  // passive has no knob, an ablation is not a law to compare: neither gets rows;
  // the bound does, and no row repeats the law at k = 1
  const std::vector<std::string> rows =
      effort_rows({"passive", "lqg", "im-smc-no-switching", "lqr-oracle"}, {0.5, 1.0, 2.0});
  EXPECT_EQ(rows, (std::vector<std::string>{"lqg@effort=0.5", "lqg@effort=2", "lqr-oracle@effort=0.5",
                                            "lqr-oracle@effort=2"}));
}

// the forces of a law over a fixed sequence of measurements
std::vector<double> forces(Controller& c) {
  std::vector<double> u;
  for (int k = 0; k < 200; ++k) {
    Measurement y;
    y.t = 1e-3 * k;
    y.a_com = 0.05 * std::sin(0.07 * k);
    y.a_floor = 0.04 * std::sin(0.07 * k + 0.3);
    y.theta = 1e-4 * std::cos(0.05 * k);
    y.theta_dot = 2e-4 * std::sin(0.05 * k);
    for (int i = 0; i < kShoes; ++i) y.gap[i] = 1e-4 * std::sin(0.03 * k + i);
    Forces f{};
    c.compute(y, f);
    u.insert(u.end(), f.begin(), f.end());
  }
  return u;
}

TEST(EffortSweep, EachKnobIsTheLawDesignedWithItsScaledWeightOrGains) {
  const CarParameters p = test::table2();
  ControllerSetup scaled;
  scaled.effort_scale = 2;
  ControllerSetup by_hand;
  by_hand.hand.at<LqrWeights>().r = scaled.hand.get<LqrWeights>().r / 4;  // r / k^2
  auto lqg = make_controller("lqg", p, scaled), lqg_by_hand = make_controller("lqg", p, by_hand);
  EXPECT_EQ(forces(*lqg), forces(*lqg_by_hand));
  // hinf designs on its own options' weights (LQG's hand weights): the registry scales those
  HinfOptions o;
  o.weights.r /= 4;
  HinfController hinf_by_hand(basis_design_model(p, scaled), p, scaled.noise, o);
  auto hinf = make_controller("hinf", p, scaled), hinf_plain = make_controller("hinf", p, ControllerSetup{});
  EXPECT_EQ(forces(*hinf), forces(hinf_by_hand));
  EXPECT_NE(forces(*hinf), forces(*hinf_plain));
  // skyhook is linear in its gains: k times the gains, k times the force
  auto one = make_controller("skyhook", p, ControllerSetup{});
  auto two = make_controller("skyhook", p, scaled);
  const std::vector<double> u1 = forces(*one), u2 = forces(*two);
  double largest = 0;
  for (size_t i = 0; i < u1.size(); ++i) {
    EXPECT_NEAR(u2[i], 2 * u1[i], 1e-9 * (1 + std::abs(u1[i]))) << i;
    largest = std::max(largest, std::abs(u1[i]));
  }
  EXPECT_GT(largest, 1e-3);  // the sequence made it push
  // im-smc: the force weight mu / k^4
  ControllerSetup smc = scaled, smc_by_hand;
  smc.identified = smc_by_hand.identified = test::analytic_as_identified(p, 0.005);
  smc.identified_outputs = smc_by_hand.identified_outputs = test::kOutputs;
  smc.actuator_lag_s = smc_by_hand.actuator_lag_s = 0.005;
  smc.identified_reading.block_mean_outputs = smc_by_hand.identified_reading.block_mean_outputs = false;
  smc_by_hand.hand.at<ImSmcOptions>().mu = smc.hand.get<ImSmcOptions>().mu / 16;
  auto s1 = make_controller("im-smc", p, smc), s2 = make_controller("im-smc", p, smc_by_hand);
  EXPECT_EQ(forces(*s1), forces(*s2));
  // softer than designed: from the hand value 1e-3 at least (a GA's mu of a few 1e-6 would stay an inversion)
  ControllerSetup soft = smc, soft_by_hand = smc_by_hand;
  soft.effort_scale = 0.5;
  soft.hand.at<ImSmcOptions>().mu = 4e-6;
  soft_by_hand.hand.at<ImSmcOptions>().mu = 1e-3 * 16;
  auto s3 = make_controller("im-smc", p, soft), s4 = make_controller("im-smc", p, soft_by_hand);
  EXPECT_EQ(forces(*s3), forces(*s4));
  ControllerSetup bad;
  bad.effort_scale = 0;
  EXPECT_THROW(make_controller("lqg", p, bad), std::invalid_argument);
  EXPECT_FALSE(has_effort_knob(controller_entry("passive")));
  EXPECT_TRUE(has_effort_knob(controller_entry("ga-skyhook")));
}

TEST(EffortSweep, TheMatchedValueIsInterpolatedOnTheFirstBracketingSegment) {
  // y = 2 x + 1 through x = 10, 20, 40: linear between the points
  const std::vector<std::pair<double, double>> line = {{10, 21}, {20, 41}, {40, 81}};
  EXPECT_DOUBLE_EQ(*value_at(line, 15), 31);
  EXPECT_DOUBLE_EQ(*value_at(line, 30), 61);
  EXPECT_DOUBLE_EQ(*value_at(line, 20), 41);  // a point itself
  EXPECT_DOUBLE_EQ(*value_at(line, 40), 81);
  EXPECT_FALSE(value_at(line, 9.99));
  EXPECT_FALSE(value_at(line, 40.01));
  // a curve whose force falls again at its end (saturation): the first segment
  // in the knob's order decides
  const std::vector<std::pair<double, double>> back = {{10, 50}, {30, 70}, {20, 60}};
  EXPECT_DOUBLE_EQ(*value_at(back, 25), 65);
  // a force that falls with the knob reads the same
  EXPECT_DOUBLE_EQ(*value_at({{40, 80}, {20, 40}}, 30), 60);
  EXPECT_FALSE(value_at({}, 1));
  EXPECT_EQ(*bracket_of(line, 15), std::make_pair(size_t{0}, size_t{1}));
  EXPECT_EQ(*bracket_of(line, 20), std::make_pair(size_t{1}, size_t{1}));
}

// a synthetic sweep: law "lqg" at force 10 k + seed, reduction 50 + 10 k; the
// reference "im-smc" at force 20 k, reduction 40 + 10 k
BenchmarkCase synthetic(const std::string& row, uint64_t seed, double force, double reduction, long id) {
  BenchmarkCase c;
  c.id = id;
  c.load = "light";
  c.controller = row;
  c.seed = seed;
  c.indicators = {{"force", {{"rms", force}, {"max", 3 * force}}}, {"power_w", force / 10}};
  c.reduction = {{"acceleration", {{"rms", reduction}, {"max", reduction}}}};
  return c;
}

TEST(EffortSweep, TheSummaryInterpolatesEachSeedsCurveAndPairsThemByForce) {
  BenchmarkResults r;
  r.loads = {"light"};
  r.controllers = {"passive", "lqg", "im-smc"};
  r.paired_reference = "im-smc";
  r.seeds = {1, 2, 3};
  r.effort_scales = {0.5, 1, 2};
  r.effort_rows = effort_rows(r.controllers, r.effort_scales);
  r.matched_force_n = 15;
  long id = 0;
  for (uint64_t s : r.seeds)
    for (double k : r.effort_scales) {
      r.cases.push_back(synthetic(k == 1 ? "lqg" : effort_row("lqg", k), s, 10 * k + s, 50 + 10 * k, id++));
      r.cases.push_back(synthetic(k == 1 ? "im-smc" : effort_row("im-smc", k), s, 20 * k, 40 + 10 * k, id++));
    }
  const nlohmann::json e = effort_json(r);
  ASSERT_TRUE(e["curves"]["light"].contains("lqg"));
  const auto& curve = e["curves"]["light"]["lqg"];
  ASSERT_EQ(curve.size(), 3u);
  EXPECT_EQ(curve[1]["row"], "lqg");
  EXPECT_DOUBLE_EQ(curve[2]["force_rms_n"]["mean"].get<double>(), 22);  // 20 + mean seed 2
  EXPECT_DOUBLE_EQ(curve[0]["power_w"]["mean"].get<double>(), 0.7);
  // lqg on seed s: force 10 k + s, reduction 50 + 10 k -> at 15 N, k = (15 - s) / 10
  // and the reduction 50 + 15 - s: 64, 63, 62
  const auto& m = e["matched"]["light"]["lqg"];
  EXPECT_NEAR(m["rms_reduction_percent"]["mean"].get<double>(), 63, 1e-12);
  EXPECT_EQ(m["rms_reduction_percent"]["n"].get<int>(), 3);
  // im-smc: force 20 k, reduction 40 + 10 k -> at 15 N, k = 0.75: 47.5 on every seed
  EXPECT_NEAR(e["matched"]["light"]["im-smc"]["rms_reduction_percent"]["mean"].get<double>(), 47.5, 1e-12);
  EXPECT_NEAR(m["paired_vs_reference"]["mean"].get<double>(), 63 - 47.5, 1e-12);
  // read between k = 1 and 2 on every seed: reductions 60 and 70, 10 points apart
  EXPECT_NEAR(m["bracket_span_points"].get<double>(), 10, 1e-12);
  // a force neither curve reaches on every seed: none, with the reason
  r.matched_force_n = 41;
  const nlohmann::json far = effort_json(r);
  EXPECT_TRUE(far["matched"]["light"]["im-smc"]["rms_reduction_percent"].is_null());
  EXPECT_NE(far["matched"]["light"]["im-smc"]["reason"].get<std::string>().find("spans 10 to 40"), std::string::npos);
  // at 30 N lqg's curve (6 to 23 N) does not reach: the lead ranks im-smc
  // among the laws that do, and names lqg
  r.matched_force_n = 30;
  const nlohmann::json led = {{"effort", effort_json(r)}, {"paired_reference", "im-smc"}};
  const std::string lead = effort_lead(led, "light");
  EXPECT_NE(lead.find("`im-smc` reduces the acceleration RMS most"), std::string::npos) << lead;
  EXPECT_NE(lead.find("of the laws whose curve reaches that force; not reached by `lqg`"), std::string::npos) << lead;
  // a scale lqg cannot be designed at: its curve goes without the point, and
  // the matched value comes from the rest (force 5 + s and 10 + s at k = 0.5
  // and 1: at 8 N the reduction 55 + 3 - s: 57, 56, 55)
  for (auto& c : r.cases)
    if (c.controller == "lqg@effort=2") c.unstable = c.design_failed = true, c.failure = "no DARE solution";
  r.matched_force_n = 8;
  const nlohmann::json cut = effort_json(r);
  EXPECT_EQ(cut["curves"]["light"]["lqg"][2]["design_failed"], "no DARE solution");
  EXPECT_EQ(cut["curves"]["light"]["lqg"][2]["n"], 0);
  EXPECT_NEAR(cut["matched"]["light"]["lqg"]["rms_reduction_percent"]["mean"].get<double>(), 56, 1e-12);
}

using elevsim::cli::Result;

ENGINE_TEST(EffortSweepCli, BenchmarkDrawsEachLawsCurveOnTheEngine) {
  const fs::path out = elevsim::cli::scratch("effort");
  const std::string args =
      "benchmark --load light --seeds 1-2 --duration 6 --warmup 2 --jobs 2 --controllers "
      "skyhook,lqg --effort-sweep 3 --matched-force 30 --out " +
      out.string();
  const Result r = elevsim::cli::run(args);
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(elevsim::cli::read_file(out / "benchmark.json"));
  EXPECT_EQ(j["effort_rows"],
            (std::vector<std::string>{"skyhook@effort=0.125", "skyhook@effort=8", "lqg@effort=0.125", "lqg@effort=8"}));
  EXPECT_FALSE(j["summary"]["light"].contains("lqg@effort=8"));  // the main tables keep the laws as they are
  for (const char* law : {"skyhook", "lqg"}) {
    const auto& curve = j["effort"]["curves"]["light"][law];
    ASSERT_EQ(curve.size(), 3u) << law;
    for (size_t i = 1; i < curve.size(); ++i)  // more knob, more force
      EXPECT_GT(curve[i]["force_rms_n"]["mean"].get<double>(), curve[i - 1]["force_rms_n"]["mean"].get<double>())
          << law << " " << i;
    // the k = 1 point is the law's own row: the benchmark's summary of it
    EXPECT_DOUBLE_EQ(curve[1]["rms_reduction_percent"]["mean"].get<double>(),
                     j["summary"]["light"][law]["acceleration"]["rms"]["mean"].get<double>())
        << law;
  }
  // lqg's curve spans 30 N: the matched value lies between its neighbours' reductions
  const auto& m = j["effort"]["matched"]["light"]["lqg"]["rms_reduction_percent"];
  ASSERT_FALSE(m.is_null()) << j["effort"]["matched"].dump();
  const auto& lqg = j["effort"]["curves"]["light"]["lqg"];
  EXPECT_GT(m["mean"].get<double>(), lqg[0]["rms_reduction_percent"]["mean"].get<double>());
  EXPECT_LT(m["mean"].get<double>(), lqg[1]["rms_reduction_percent"]["mean"].get<double>());
  const std::string md = elevsim::cli::read_file(out / "report.md");
  EXPECT_NE(md.find("at equal effort"), std::string::npos);
  EXPECT_NE(md.find("| lqg | 1 |"), std::string::npos);
}

ENGINE_TEST(EffortSweepCli, BadFlagsAreRefusedNamingTheFlag) {
  const fs::path out = elevsim::cli::scratch("effort_bad");
  const std::string small = "benchmark --load light --seeds 1-2 --duration 4 --warmup 1 --out " + out.string() + " ";
  elevsim::cli::expect_usage_error(small + "--matched-force 30", "--matched-force", out);
  elevsim::cli::expect_usage_error(small + "--effort-sweep 1", "--effort-sweep", out);
  elevsim::cli::expect_usage_error(small + "--effort-sweep 3 --matched-force -1", "--matched-force", out);
  elevsim::cli::expect_usage_error(small + "--effort-sweep 3 --controllers passive", "--effort-sweep", out);
  elevsim::cli::expect_usage_error(small + "--effort-sweep 3 --mismatch mass=0.1 --draws 2", "--effort-sweep", out);
}

}  // namespace
}  // namespace elevsim
