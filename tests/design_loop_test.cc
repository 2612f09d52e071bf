// Stability counted right: a law unstable on its own design model is refused
// before it runs (exit 3's SimulationError), and a run that settles into an
// oscillation is counted with the unstable ones.
#include <gtest/gtest.h>

#include <cmath>

#include "cases/benchmark/benchmark_mismatch.h"
#include "cases/benchmark/benchmark_report.h"
#include "cases/controller_preparation.h"
#include "plugin/simulation_error.h"

namespace elevsim {
namespace {

class WithRadius final : public Controller {
 public:
  explicit WithRadius(double rho) : rho_(rho) {}
  std::string name() const override { return "with-radius"; }
  std::string sensors_used() const override { return "none"; }
  void reset() override {}
  void compute(const Measurement&, Forces& u) override { u.fill(0); }
  double design_loop_spectral_radius() const override { return rho_; }

 private:
  double rho_;
};

TEST(DesignLoop, ALawUnstableOnItsOwnDesignModelIsRefusedNamingItAndTheRadius) {
  try {
    refuse_unstable_design_loop(WithRadius(1.2));
    FAIL() << "an unstable design loop was accepted";
  } catch (const SimulationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("with-radius"), std::string::npos) << what;
    EXPECT_NE(what.find("1.2"), std::string::npos) << what;
    EXPECT_NE(what.find("unstable"), std::string::npos) << what;
  }
  EXPECT_THROW(refuse_unstable_design_loop(WithRadius(1.001)), SimulationError);
  EXPECT_NO_THROW(refuse_unstable_design_loop(WithRadius(1.0)));  // an integrator: marginal, let through
  EXPECT_NO_THROW(refuse_unstable_design_loop(WithRadius(0.999)));
  EXPECT_NO_THROW(refuse_unstable_design_loop(WithRadius(std::nan(""))));  // no linear design loop
}

BenchmarkCase case_of(const std::string& controller, int draw, double late_rms, double saturated, double rms_value) {
  BenchmarkCase c;
  c.load = "light";
  c.controller = controller;
  c.seed = 1;
  c.draw = draw;
  c.late_rms = late_rms;
  c.saturated_tick_share = saturated;
  for (const char* k : {"acceleration", "displacement", "angle", "angular_acceleration"})
    c.indicators[k] = {{"max", rms_value}, {"rms", rms_value}};
  return c;
}

TEST(DesignLoop, ARunThatSettlesIntoAnOscillationCountsAsUnstable) {
  // the passive car's last third at 1.0 m/s^2 RMS; a law above it, or at its
  // force limit on most ticks, oscillates; a law below it does not
  EXPECT_TRUE(sustained_oscillation(1.5, 1.0, 0.0));
  EXPECT_TRUE(sustained_oscillation(0.2, 1.0, 0.6));
  EXPECT_FALSE(sustained_oscillation(0.2, 1.0, 0.4));
  BenchmarkResults r;
  r.loads = {"light"};
  r.controllers = {"passive", "a", "b"};
  r.baseline = "passive";
  r.seeds = {1};
  for (int draw : {0, 1}) {
    r.cases.push_back(case_of("passive", draw, 1.0, 0.0, 1.0));
    r.cases.push_back(case_of("a", draw, draw == 1 ? 1.5 : 0.2, 0.0, draw == 1 ? 2.0 : 0.3));
    r.cases.push_back(case_of("b", draw, 0.2, 0.0, 0.3));
  }
  compute_reductions(r);
  EXPECT_FALSE(r.cases[1].oscillating);
  EXPECT_TRUE(r.cases[4].oscillating);
  EXPECT_FALSE(r.cases[5].oscillating);
  r.draws = 1;
  const nlohmann::json s = mismatch_summary(r);
  EXPECT_EQ(s["light"]["a"]["n_unstable"].get<int>(), 1);
  EXPECT_EQ(s["light"]["a"]["n_oscillating"].get<int>(), 1);
  EXPECT_DOUBLE_EQ(s["light"]["a"]["unstable_share"].get<double>(), 1.0);
  EXPECT_EQ(s["light"]["b"]["n_unstable"].get<int>(), 0);
  // the oscillating run keeps its reduction in the ranking: 100 (1 - 2 / 1) = -100 %
  EXPECT_DOUBLE_EQ(s["light"]["a"]["median"].get<double>(), -100.0);
}

}  // namespace
}  // namespace elevsim
