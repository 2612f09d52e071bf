// A population of cars, commissioned (cases/benchmark/benchmark_population.h): a car's
// commissioning identifies that car (its model's modes follow the drawn car,
// not the nominal one) while its designs read the nominal datasheet; elevsim
// benchmark --population --cars designs the commissioned laws per car, keeps
// the NAME@nominal twins on the nominal car, and summarises over cars x seeds
// with statistics recomputed here; bad flags are refused naming the flag.
#include "cases/benchmark/benchmark_population.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "analysis/bootstrap.h"
#include "cases/benchmark/benchmark_mismatch.h"
#include "cases/controller_preparation.h"
#include "controllers/model/car_state_space.h"
#include "controllers/model/modal_analysis.h"
#include "plugin/plant_perturbation.h"
#include "tests/cli_process.h"
#include "tests/mujoco_fixture.h"

namespace elevsim {
namespace {

namespace fs = std::filesystem;
using elevsim::cli::Result;
using elevsim::cli::scratch;

PlantPerturbation mass_factor(double f) {
  PlantPerturbation p;
  p.factor[kPlantMass] = f;
  return p;
}

// the modes below 5 Hz (the car body's translation and tilt), by frequency
std::vector<Mode> body_modes(const std::vector<Mode>& all) {
  std::vector<Mode> m;
  for (const auto& x : all)
    if (x.frequency_hz < 5) m.push_back(x);
  return m;
}

ENGINE_TEST(Population, ACommissionedCarIsIdentifiedOnThatCarAndDesignedOnTheDatasheet) {
  const EngineModel nominal = EngineModel::load("", {"light"});
  const ControlOptions control;  // typical sensors, installation commissioning, identified basis
  RailOptions rail;
  rail.seed = 1000000;
  const PreparationOptions prep;
  const PreparedController factory = prepare_controller("lqg", nominal, control, rail, prep);
  std::vector<double> translation;  // the identified translation mode of each car (Hz)
  std::vector<double> truth;
  for (double f : {0.8, 1.25}) {
    const EngineModel car = perturbed_engine(nominal, mass_factor(f));
    CarCommissioning commissioning;
    RailOptions car_rail = rail;
    car_rail.seed += kCarSeedStride;
    const PreparedController p = commissioning.commission("lqg", factory, nominal, car, control, car_rail, prep);
    ASSERT_TRUE(p.setup.identified);
    EXPECT_EQ(p.report["identified"]["experiment_seed"].get<uint64_t>(), car_rail.seed + kIdentificationSeedOffset);
    EXPECT_DOUBLE_EQ(p.setup.identified_reading.car_mass_kg,
                     nominal.parameters().m_c);  // the datasheet, not the drawn mass
    const auto id = body_modes(discrete_modes(p.setup.identified->A, p.setup.identified->dt));
    const auto tr = body_modes(continuous_modes(make_state_space(car.parameters()).A));
    ASSERT_EQ(id.size(), 2u) << f;
    ASSERT_EQ(tr.size(), 2u) << f;
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(id[k].frequency_hz, tr[k].frequency_hz, 0.02 * tr[k].frequency_hz) << f;
    translation.push_back(id[0].frequency_hz);
    truth.push_back(tr[0].frequency_hz);
    // the same law on another car: a second identification, not the first one's
    CarCommissioning again;
    const PreparedController q = again.commission("im-smc", factory, nominal, car, control, car_rail, prep);
    EXPECT_TRUE(q.setup.identified->A.isApprox(p.setup.identified->A, 1e-12));  // the same seed: the same model
    // with the drawing fitted to the identification, the law's car mass moves most of the way to the built car's
    PreparationOptions fitting = prep;
    fitting.fit_datasheet = true;
    CarCommissioning fitted;
    const PreparedController r = fitted.commission("im-smc", factory, nominal, car, control, car_rail, fitting);
    const double m = car.parameters().m_c, m0 = nominal.parameters().m_c;
    EXPECT_LT(std::abs(r.setup.identified_reading.car_mass_kg - m), 0.35 * std::abs(m0 - m)) << f;
    ASSERT_TRUE(r.report["identified"].contains("datasheet_fit"));
    EXPECT_LT(r.report["identified"]["datasheet_fit"]["residual_fitted"].get<double>(),
              r.report["identified"]["datasheet_fit"]["residual_datasheet"].get<double>());
  }
  // the lighter car's mode is higher, by the drawn cars' own ratio (about sqrt(1.25 / 0.8) on the mass-led mode)
  EXPECT_GT(truth[0] / truth[1], 1.08);
  EXPECT_NEAR(translation[0] / translation[1], truth[0] / truth[1], 0.02 * truth[0] / truth[1]);
  // the factory's model is the nominal car's: it follows neither
  const auto f0 = body_modes(discrete_modes(factory.setup.identified->A, factory.setup.identified->dt));
  EXPECT_GT(std::abs(f0[0].frequency_hz - translation[0]), 0.03 * translation[0]);
  EXPECT_GT(std::abs(f0[0].frequency_hz - translation[1]), 0.03 * translation[1]);
}

TEST(PopulationRows, NominalTwinsNameTheirLawAndItsDesign) {
  EXPECT_EQ(registry_name("lqg@nominal"), "lqg");
  EXPECT_EQ(registry_name("lqg"), "lqg");
  EXPECT_TRUE(is_nominal_design("im-smc@nominal"));
  EXPECT_FALSE(is_nominal_design("@nominal"));
  const auto twins = nominal_design_twins({"passive", "skyhook", "lqg", "im-smc", "lqr-oracle", "im-smc-no-switching"});
  EXPECT_EQ(twins, (std::vector<std::string>{"lqg@nominal", "im-smc@nominal"}));
  EXPECT_EQ(nominal_design_control("lqg@nominal", ControlOptions{}).design_model, DesignBasis::Analytic);
  EXPECT_EQ(nominal_design_control("im-smc@nominal", ControlOptions{}).design_model, ControlOptions{}.design_model);
}

Result benchmark(const std::string& args) { return elevsim::cli::run("benchmark " + args); }

const std::string kSpec = "mass=0.15,inertia=0.15,k1=0.15,k2=0.2,c1=0.3,c2=0.3,lag=0.2";

TEST(BenchmarkPopulationCli, BadFlagsExitWithStatusTwoNamingTheFlagAndWriteNothing) {
  const fs::path out = scratch("bad");
  const std::string small = "--load light --duration 4 --warmup 1 --controllers passive,lqg ";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"--cars 2", "--cars"},
      {"--population mass=0.1", "--cars"},
      {"--population foo=0.1 --cars 2", "--population"},
      {"--population mass=1.2 --cars 2", "--population"},
      {"--population mass=0.1 --cars 0", "--cars"},
      {"--population mass=0.1 --cars 1001", "--cars"},
      {"--population mass=0.1 --cars 2 --mismatch mass=0.1 --draws 2", "--mismatch"},
      {"--population mass=0.1 --cars 2 --design-model analytic", "--design-model"},
      {"--seeds 12000-12001 --population mass=0.1 --cars 1 --preparation-seed 1", "--preparation-seed"},
      {"--drift mass=1.5", "--drift"},
      {"--population mass=0.1 --cars 1 --drift mass=0", "--drift"},
      {"--population mass=0.1 --cars 1 --drift foo=1.2", "--drift"},
      {"--population mass=0.1 --cars 1 --drift mass=1.5,mass=1.2", "--drift"}};
  for (const auto& [flags, flag] : bad) {
    const std::string seeds = flags.find("--seeds") == std::string::npos ? "--seeds 1-2 " : "";
    const Result r = benchmark(small + seeds + flags + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << flags << "\n" << r.output;
    EXPECT_NE(r.output.find(flag), std::string::npos) << flags << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << flags;
  }
}

TEST(BenchmarkPopulationCli, EachCarIsCommissionedAndTheSummaryIsOfCarsTimesSeedsOnOneJobAsOnTwo) {
  const std::string args =
      "--load light --seeds 1-2 --duration 4 --warmup 1 --controllers passive,lqg,lqr-oracle "
      "--reference lqg --population " +
      kSpec + " --cars 2 --out ";
  const fs::path out = scratch("population");
  const Result r = benchmark("--jobs 2 " + args + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(elevsim::cli::read_file(out / "benchmark.json"));
  EXPECT_EQ(j["controllers"], nlohmann::json({"passive", "lqg", "lqg@nominal", "lqr-oracle"}));
  EXPECT_EQ(j["population"]["cars"].get<int>(), 2);
  ASSERT_EQ(j["population_cars"]["light"].size(), 2u);
  for (int k = 1; k <= 2; ++k) {
    const auto& car = j["population_cars"]["light"][k - 1];
    EXPECT_EQ(car["car"].get<int>(), k);
    EXPECT_EQ(car["commissioning"]["rail_seed"].get<uint64_t>(), 1000000u + kCarSeedStride * k);
    EXPECT_EQ(car["commissioning"]["experiment_seed"].get<uint64_t>(),
              1000000u + kCarSeedStride * k + kIdentificationSeedOffset);
    EXPECT_FALSE(car["commissioning"]["modes_identified"].empty());
    const PlantPerturbation f = draw_perturbation(parse_mismatch(kSpec, "--population"), k, "light");
    EXPECT_DOUBLE_EQ(car["plant_factors"]["mass"].get<double>(), f.factor[kPlantMass]);
  }
  // lqg designed on each car: its design loop differs from car to car; lqg@nominal's is one design
  std::map<std::string, std::set<double>> radius;
  std::map<std::string, std::vector<std::vector<double>>> runs;  // by row: per car its seeds' reductions
  std::map<std::pair<int, uint64_t>, double> ref;
  for (const auto& c : j["cases"]) {
    const int draw = c["draw"].get<int>();
    if (draw == 0 || c["controller"] == "passive") continue;
    const std::string row = c["controller"];
    if (!c["design_spectral_radius"].is_null()) radius[row].insert(c["design_spectral_radius"].get<double>());
    ASSERT_FALSE(c["unstable"].get<bool>());
    const double v = c["reduction_percent"]["acceleration"]["rms"].get<double>();
    runs[row].resize(2);
    runs[row][draw - 1].push_back(v);
    if (row == "lqg") ref[{draw, c["seed"].get<uint64_t>()}] = v;
  }
  EXPECT_EQ(radius["lqg"].size(), 2u);
  EXPECT_EQ(radius["lqg@nominal"].size(), 1u);
  EXPECT_EQ(radius["lqr-oracle"].size(), 2u);  // the bound on each car's truth
  for (const auto& [row, cars] : runs) {
    const auto& s = j["population_summary"]["light"][row];
    std::vector<double> all;
    for (const auto& v : cars) all.insert(all.end(), v.begin(), v.end());
    ASSERT_EQ(all.size(), 4u) << row;
    EXPECT_EQ(s["n"].get<int>(), 4);
    EXPECT_EQ(s["n_cars"].get<int>(), 2);
    std::sort(all.begin(), all.end());
    EXPECT_NEAR(s["median"].get<double>(), 0.5 * (all[1] + all[2]), 1e-9) << row;
    EXPECT_NEAR(s["p5"].get<double>(), all[0] + 0.15 * (all[1] - all[0]), 1e-9) << row;
    EXPECT_DOUBLE_EQ(s["worst"].get<double>(), all[0]) << row;
    if (row == "lqg") {
      EXPECT_FALSE(s.contains("paired_vs_reference"));
      continue;
    }
    double d = 0;
    for (const auto& c : j["cases"])
      if (c["controller"] == row && c["draw"].get<int>() > 0)
        d += (c["reduction_percent"]["acceleration"]["rms"].get<double>() -
              ref.at({c["draw"].get<int>(), c["seed"].get<uint64_t>()})) /
             4;
    EXPECT_NEAR(s["paired_vs_reference"]["mean"].get<double>(), d, 1e-9) << row;
    // the bootstrap's interval holds the median of every resample: within the runs' range
    EXPECT_GE(s["median_ci95"][0].get<double>(), all[0] - 1e-9);
    EXPECT_LE(s["median_ci95"][1].get<double>(), all[3] + 1e-9);
  }
  const std::string md = elevsim::cli::read_file(out / "report.md");
  EXPECT_NE(md.find("a population of 2 cars"), std::string::npos) << md;
  EXPECT_NE(md.find("lqg@nominal (designed once on the nominal car's analytic model)"), std::string::npos) << md;
  // the cars commissioned on one job as on two: the same bytes
  const fs::path one = scratch("population_one_job");
  ASSERT_EQ(benchmark("--jobs 1 " + args + one.string()).status, 0);
  EXPECT_EQ(elevsim::cli::read_file(one / "benchmark.json"), elevsim::cli::read_file(out / "benchmark.json"));
  EXPECT_EQ(elevsim::cli::read_file(one / "benchmark.csv"), elevsim::cli::read_file(out / "benchmark.csv"));
}

TEST(BenchmarkPopulationCli, ADriftComesAfterTheCommissioningWhichDoesNotSeeIt) {
  const fs::path out = scratch("drift");
  const Result r = benchmark(
      "--load light --seeds 1-2 --duration 4 --warmup 1 --controllers passive,lqg,lqr-oracle --reference lqg "
      "--population mass=0.1 --cars 1 --drift mass=1.5,inertia=1.5,lag=1.2 --out " +
      out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(elevsim::cli::read_file(out / "benchmark.json"));
  EXPECT_DOUBLE_EQ(j["population"]["drift"]["factors"]["mass"].get<double>(), 1.5);
  const auto& car = j["population_cars"]["light"][0];
  const double m = car["plant"]["mass_kg"].get<double>();  // the car as commissioned
  EXPECT_NEAR(car["drifted_plant"]["mass_kg"].get<double>(), 1.5 * m, 1e-9 * m);
  EXPECT_NEAR(car["drifted_plant"]["actuator_lag_s"].get<double>(), 1.2 * car["plant"]["actuator_lag_s"].get<double>(),
              1e-15);
  // the identification saw the car before the drift: its translation mode is that car's, not the loaded one's
  const EngineModel nominal = EngineModel::load("", {"light"});
  PlantPerturbation before, after;
  before.factor[kPlantMass] = car["plant_factors"]["mass"].get<double>();
  after = before;
  after.factor[kPlantMass] *= 1.5;
  after.factor[kPlantInertia] *= 1.5;
  const auto f_before =
      body_modes(continuous_modes(make_state_space(perturbed_engine(nominal, before).parameters()).A));
  const auto f_after = body_modes(continuous_modes(make_state_space(perturbed_engine(nominal, after).parameters()).A));
  const double identified = car["commissioning"]["modes_identified"][0]["frequency_hz"].get<double>();
  EXPECT_NEAR(identified, f_before[0].frequency_hz, 0.02 * f_before[0].frequency_hz);
  EXPECT_GT(std::abs(identified - f_after[0].frequency_hz), 0.1 * f_after[0].frequency_hz);
  // every perturbed case simulates the drifted car
  for (const auto& c : j["cases"])
    if (c["draw"].get<int>() == 1) {
      EXPECT_NEAR(c["plant"]["mass_kg"].get<double>(), 1.5 * m, 1e-9 * m);
    }
}

}  // namespace
}  // namespace elevsim
