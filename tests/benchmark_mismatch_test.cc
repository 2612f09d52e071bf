// Plant mismatch: a perturbed plant is the one the engine simulates, its
// draws are fixed by (draw, load), and elevsim benchmark --mismatch --draws
// reports them; bad specs are refused naming the flag.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "controllers/instrumentation.h"
#include "controllers/model/car_state_space.h"
#include "controllers/model/modal_analysis.h"
#include "plugin/engine_simulation.h"
#include "plugin/plant_perturbation.h"
#include "plugin/rail_profile.h"
#include "tests/cli_process.h"
#include "tests/mujoco_fixture.h"

namespace elevsim {
namespace {

namespace fs = std::filesystem;

PlantPerturbation factors(double mass, double inertia, double k1, double k2, double c1, double c2, double lag) {
  PlantPerturbation p;
  p.factor = {mass, inertia, k1, k2, c1, c2, lag};
  return p;
}

std::vector<Mode> modes(const CarParameters& p) { return continuous_modes(make_state_space(p).A); }

double passive_acceleration_rms(const EngineModel& e) {
  RailContext c;
  c.duration_s = 4;
  c.h = e.parameters().h;
  c.seed = 3;
  const auto rail = make_rail("white", c);
  SimulationOptions o;
  o.duration_s = 4;
  const Table t = simulate_engine(e, nullptr, *rail, o);
  const auto& time = t.column("t");
  const auto& a = t.column("a_com");
  double ss = 0;
  long n = 0;
  for (size_t k = 0; k < a.size(); ++k)
    if (time[k] >= 1) ss += a[k] * a[k], ++n;
  return std::sqrt(ss / n);
}

ENGINE_TEST(PlantMismatch, APerturbedModelCarriesTheFactorsAndTheNominalOneIsUntouched) {
  const EngineModel nominal = EngineModel::load("", {"heavy"});
  const CarParameters p0 = nominal.parameters();
  const EngineModel e = perturbed_engine(nominal, factors(1.3, 0.8, 1.2, 0.9, 1.5, 0.6, 1.4));
  const CarParameters p = e.parameters();
  EXPECT_NE(e.model(), nominal.model());
  EXPECT_DOUBLE_EQ(p.m_c, 1.3 * p0.m_c);
  EXPECT_DOUBLE_EQ(p.I_c, 0.8 * p0.I_c);
  EXPECT_DOUBLE_EQ(e.model()->body_subtreemass[e.idx().car_body], 1.3 * p0.m_c);  // mj_setConst ran
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(p.k1[i], 1.2 * p0.k1[i]);
    EXPECT_DOUBLE_EQ(p.k2[i], 0.9 * p0.k2[i]);
    EXPECT_DOUBLE_EQ(p.c1[i], 1.5 * p0.c1[i]);
    EXPECT_DOUBLE_EQ(p.c2[i], 0.6 * p0.c2[i]);
    EXPECT_DOUBLE_EQ(p.m_r[i], p0.m_r[i]);
    EXPECT_DOUBLE_EQ(p.u_max[i], p0.u_max[i]);
  }
  EXPECT_DOUBLE_EQ(nominal.parameters().m_c, 3000);  // the nominal car is its own
  EXPECT_DOUBLE_EQ(nominal.model()->body_mass[nominal.idx().car_body], 3000);
  const nlohmann::json j = plant_json(e, 0.005 * 1.4);
  EXPECT_DOUBLE_EQ(j["mass_kg"].get<double>(), 3900);
  EXPECT_DOUBLE_EQ(j["k2_n_m"][3].get<double>(), 0.9 * p0.k2[3]);
  EXPECT_DOUBLE_EQ(j["actuator_lag_s"].get<double>(), 0.007);
}

ENGINE_TEST(PlantMismatch, ModeFrequenciesMoveAsTheSquareRootOfStiffnessOverMass) {
  const EngineModel nominal = EngineModel::load("");
  const std::vector<Mode> m0 = modes(nominal.parameters());
  // k x 1.21 and c x 1.1 with the masses kept: s -> 1.1 s for every mode, exactly
  const std::vector<Mode> stiff = modes(perturbed_engine(nominal, factors(1, 1, 1.21, 1.21, 1.1, 1.1, 1)).parameters());
  ASSERT_EQ(stiff.size(), m0.size());
  for (size_t i = 0; i < m0.size(); ++i) {
    EXPECT_NEAR(stiff[i].frequency_hz / m0[i].frequency_hz, 1.1, 1e-6) << "mode " << i;
    EXPECT_NEAR(stiff[i].zeta, m0[i].zeta, 1e-6) << "mode " << i;
  }
  // the car body 1.44 times heavier: its translation and tilt modes (the two
  // lowest) drop by 1.2, the light rollers' modes hardly move
  const std::vector<Mode> heavy = modes(perturbed_engine(nominal, factors(1.44, 1.44, 1, 1, 1, 1, 1)).parameters());
  for (size_t i = 0; i < 2; ++i) EXPECT_NEAR(m0[i].frequency_hz / heavy[i].frequency_hz, 1.2, 0.01) << "mode " << i;
  for (size_t i = 2; i < m0.size(); ++i) EXPECT_NEAR(heavy[i].frequency_hz / m0[i].frequency_hz, 1.0, 0.02) << i;
}

ENGINE_TEST(PlantMismatch, TheEngineSimulatesThePerturbedPlant) {
  const EngineModel nominal = EngineModel::load("");
  const double a0 = passive_acceleration_rms(nominal);
  const double heavier = passive_acceleration_rms(perturbed_engine(nominal, factors(1.3, 1.3, 1, 1, 1, 1, 1)));
  const double stiffer = passive_acceleration_rms(perturbed_engine(nominal, factors(1, 1, 1.3, 1.3, 1, 1, 1)));
  const double same = passive_acceleration_rms(perturbed_engine(nominal, PlantPerturbation{}));
  EXPECT_EQ(same, a0);  // factors of 1: the same run, bit for bit
  // through the springs the rail shakes a heavier car less, a stiffer one more
  EXPECT_LT(heavier, 0.95 * a0);
  EXPECT_GT(stiffer, 1.05 * a0);
}

TEST(PlantDraws, AreFixedByTheDrawAndTheLoadAndStayWithinTheHalfWidths) {
  MismatchSpec spec;
  spec.half_width = {0.3, 0.3, 0.2, 0.3, 0.5, 0.5, 0.5};
  for (int j = 0; j < kPlantParameters; ++j) EXPECT_EQ(draw_perturbation(spec, 0, "light").factor[j], 1.0);
  const PlantPerturbation a = draw_perturbation(spec, 3, "light"), b = draw_perturbation(spec, 3, "light");
  EXPECT_EQ(a.factor, b.factor);
  EXPECT_NE(a.factor, draw_perturbation(spec, 4, "light").factor);
  EXPECT_NE(a.factor, draw_perturbation(spec, 3, "heavy").factor);
  MismatchSpec mass_only;
  mass_only.half_width[kPlantMass] = 0.3;
  const PlantPerturbation m = draw_perturbation(mass_only, 3, "light");
  EXPECT_EQ(m.factor[kPlantMass], a.factor[kPlantMass]);  // independent of the other keys
  for (int j = 1; j < kPlantParameters; ++j) EXPECT_EQ(m.factor[j], 1.0);
  double lo = 2, hi = 0;
  for (uint64_t d = 1; d <= 2000; ++d) {
    const PlantPerturbation p = draw_perturbation(spec, d, "heavy");
    for (int j = 0; j < kPlantParameters; ++j) {
      EXPECT_GE(p.factor[j], 1 - spec.half_width[j]);
      EXPECT_LE(p.factor[j], 1 + spec.half_width[j]);
    }
    lo = std::min(lo, p.factor[kPlantC1]), hi = std::max(hi, p.factor[kPlantC1]);
  }
  EXPECT_LT(lo, 0.51);  // the draws fill the interval
  EXPECT_GT(hi, 1.49);
  spec.half_width[kPlantK2] = 1.0;
  EXPECT_THROW(spec.validate(), std::invalid_argument);
}

using elevsim::cli::Result;

Result benchmark(const std::string& args) { return elevsim::cli::run("benchmark " + args); }

using elevsim::cli::scratch;

std::string read(const fs::path& p) { return elevsim::cli::read_file(p); }

const std::string kSpec = "mass=0.3,inertia=0.3,k1=0.2,k2=0.3,c1=0.5,c2=0.5,lag=0.5";

TEST(BenchmarkMismatchCli, BadSpecsExitWithStatusTwoNamingTheFlagAndWriteNothing) {
  const fs::path out = scratch("bad");
  const std::string small = "--load light --seeds 1-2 --duration 4 --warmup 1 --controllers passive ";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"--mismatch foo=0.1 --draws 2", "--mismatch"},
      {"--mismatch mass=-0.1 --draws 2", "--mismatch"},
      {"--mismatch mass=1 --draws 2", "--mismatch"},
      {"--mismatch mass=1.5 --draws 2", "--mismatch"},
      {"--mismatch mass=x --draws 2", "--mismatch"},
      {"--mismatch mass --draws 2", "--mismatch"},
      {"--mismatch mass=0.1,mass=0.2 --draws 2", "--mismatch"},
      {"--mismatch mass=0.1, --draws 2", "--mismatch"},
      {"--mismatch mass=0.1", "--mismatch"},
      {"--draws 2", "--draws"},
      {"--mismatch mass=0.1 --draws 0", "--draws"},
      {"--mismatch mass=0.1 --draws 2.5", "--draws"},
      {"--mismatch mass=0.1 --draws 2 --mismatch-seeds 5", "--mismatch-seeds"},
      {"--mismatch mass=0.1 --draws 2 --mismatch-seeds 2-1", "--mismatch-seeds"},
      {"--mismatch-seeds 1", "--mismatch-seeds"}};
  for (const auto& [flags, flag] : bad) {
    const Result r = benchmark(small + flags + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << flags << "\n" << r.output;
    EXPECT_NE(r.output.find(flag), std::string::npos) << flags << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << flags;
  }
}

// passive and lqg on two seeds and two plants drawn by kSpec, on `jobs` jobs
Result two_draws(int jobs, const fs::path& out) {
  return benchmark("--load light --seeds 1-2 --duration 4 --warmup 1 --controllers passive,lqg --jobs " +
                   std::to_string(jobs) + " --mismatch " + kSpec + " --draws 2 --out " + out.string());
}

TEST(BenchmarkMismatchCli, TwoDrawsGiveTheSummaryAndThePlantsOfTheDrawsOnOneJobAsOnTwo) {
  const fs::path out = scratch("run");
  const Result r = two_draws(2, out);
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(read(out / "benchmark.json"));
  EXPECT_EQ(j["mismatch"]["spec"], kSpec);
  EXPECT_EQ(j["mismatch"]["draws"].get<int>(), 2);
  EXPECT_EQ(j["mismatch"]["seeds"], nlohmann::json({1}));  // the first of --seeds
  MismatchSpec spec;
  spec.half_width = {0.3, 0.3, 0.2, 0.3, 0.5, 0.5, 0.5};
  const EngineModel nominal = EngineModel::load("", {"light"});
  const CarParameters p0 = nominal.parameters();
  ASSERT_EQ(j["cases"].size(), 2u * (2 + 2));  // passive and lqg: seeds 1, 2 nominal, then draws 1, 2 on seed 1
  int perturbed = 0;
  for (const auto& c : j["cases"]) {
    const int draw = c["draw"].get<int>();
    const PlantPerturbation p = draw_perturbation(spec, draw, "light");
    const auto& f = p.factor;
    for (int k = 0; k < kPlantParameters; ++k)
      EXPECT_DOUBLE_EQ(c["plant_factors"][kPlantParameterInfo[k].key].get<double>(), f[k]) << draw;
    const auto& plant = c["plant"];
    EXPECT_DOUBLE_EQ(plant["mass_kg"].get<double>(), p0.m_c * f[kPlantMass]);
    EXPECT_DOUBLE_EQ(plant["inertia_kgm2"].get<double>(), p0.I_c * f[kPlantInertia]);
    EXPECT_DOUBLE_EQ(plant["k1_n_m"][0].get<double>(), p0.k1[0] * f[kPlantK1]);
    EXPECT_DOUBLE_EQ(plant["k2_n_m"][1].get<double>(), p0.k2[1] * f[kPlantK2]);
    EXPECT_DOUBLE_EQ(plant["c1_n_s_m"][2].get<double>(), p0.c1[2] * f[kPlantC1]);
    EXPECT_DOUBLE_EQ(plant["c2_n_s_m"][3].get<double>(), p0.c2[3] * f[kPlantC2]);
    EXPECT_DOUBLE_EQ(plant["actuator_lag_s"].get<double>(), kDefaultActuatorLag_s * f[kPlantLag]);
    if (draw > 0) {
      ++perturbed;
      EXPECT_EQ(c["seed"].get<uint64_t>(), 1u);
      EXPECT_NE(f[kPlantMass], 1.0);
    }
  }
  EXPECT_EQ(perturbed, 4);
  // the nominal summary is of draw 0 alone
  EXPECT_EQ(j["summary"]["light"]["lqg"]["acceleration"]["rms"]["n"].get<int>(), 2);
  const auto& s = j["mismatch_summary"]["light"]["lqg"];
  EXPECT_EQ(s["n"].get<int>(), 2);
  EXPECT_FALSE(j["mismatch_summary"]["light"].contains("passive"));
  std::vector<double> v;
  for (const auto& c : j["cases"])
    if (c["controller"] == "lqg" && c["draw"].get<int>() > 0 && !c["unstable"].get<bool>())
      v.push_back(c["reduction_percent"]["acceleration"]["rms"].get<double>());
  // a run that settled into an oscillation counts as unstable but keeps its reduction in the ranking;
  // one the engine stopped has none and ranks below every other
  EXPECT_LE(s["n_oscillating"].get<int>(), s["n_unstable"].get<int>());
  if (s["n_unstable"].get<int>() == s["n_oscillating"].get<int>()) {
    ASSERT_EQ(v.size(), 2u);
    EXPECT_NEAR(s["median"].get<double>(), 0.5 * (v[0] + v[1]), 1e-9);
    EXPECT_DOUBLE_EQ(s["worst"].get<double>(), std::min(v[0], v[1]));
    EXPECT_NEAR(s["p5"].get<double>(), std::min(v[0], v[1]) + 0.05 * std::abs(v[0] - v[1]), 1e-9);
  } else {
    EXPECT_TRUE(s["worst"].is_null());
  }
  EXPECT_GE(s["unstable_share"].get<double>(), 0);
  EXPECT_LE(s["saturated_share"].get<double>(), 1);
  const std::string md = read(out / "report.md");
  EXPECT_NE(md.find("plant mismatch"), std::string::npos) << md;
  EXPECT_NE(read(out / "benchmark.csv").find("mass_factor"), std::string::npos);
  // the draws are the same on one job as on two: the same bytes
  const fs::path one = scratch("run_one_job");
  const Result r1 = two_draws(1, one);
  ASSERT_EQ(r1.status, 0) << r1.output;
  EXPECT_EQ(read(one / "benchmark.json"), read(out / "benchmark.json"));
  EXPECT_EQ(read(one / "benchmark.csv"), read(out / "benchmark.csv"));
}

}  // namespace
}  // namespace elevsim
