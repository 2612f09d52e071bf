// Online identification of the lifted model inside the control callback
// (OnlineIdentifier): the one-step prediction error of a PRBS experiment on the
// engine, and its recovery after a light-to-heavy load change in the run.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "controllers/identification/excitation_controller.h"
#include "controllers/identification/online_identifier.h"
#include "controllers/laws/passive_controller.h"
#include "controllers/model/control_design_model.h"  // kGravity
#include "plugin/engine_simulation.h"
#include "tests/mujoco_fixture.h"
#include "tests/test_models.h"

namespace elevsim {
namespace {

using test::mean_square_between;

struct Experiment {
  Table table;
  long updates;
};

std::unique_ptr<Controller> prbs() {
  return std::make_unique<ExcitationController>(ExcitationController::Kind::Prbs, 100, 11);
}

// the identification watching `inner` on the light car, sensor noise on, an
// exact rail map (a recorded rail) unless told, the heavy car from change_s on
// if change_s >= 0
Experiment watch(std::unique_ptr<Controller> inner, double duration_s, double change_s,
                 OnlineIdentifierOptions opt = {}, RailMapOptions map = {0, 0, 1}) {
  const EngineModel light = EngineModel::load(""), heavy = EngineModel::load("", {"heavy"});
  const auto rail = test::rail_for(light, duration_s, 7);
  OnlineIdentifier id(std::move(inner), 1e-3, light.parameters().floor_height, opt);
  SimulationOptions o;
  o.duration_s = duration_s;
  o.host.rail_map = map;
  if (change_s >= 0) o.load_change = {change_s, heavy.parameters().m_c, heavy.parameters().I_c};
  o.extra.push_back({"e_theta", [&id] { return id.prediction_error()(0); }});
  o.extra.push_back({"e_xdd", [&id] { return id.prediction_error()(1); }});
  o.extra.push_back({"e_thetadd", [&id] { return id.prediction_error()(2); }});
  Table t = simulate_engine(light, &id, *rail, o);
  return {std::move(t), id.updates()};
}
Experiment prbs_run(double duration_s, double change_s, OnlineIdentifierOptions opt = {}) {
  return watch(prbs(), duration_s, change_s, opt);
}

ENGINE_TEST(OnlineIdentification, PredictsTheCarOneStepAheadInTheCallback) {
  const Experiment e = prbs_run(12, -1);
  EXPECT_EQ(e.updates, 12000 / 5 - 4);  // one update per 5 ms once the window of p = 4 is full
  // the one-step prediction error against the output itself, over 6-12 s
  const double ex = std::sqrt(mean_square_between(e.table, "e_xdd", 6, 12)),
               x = std::sqrt(mean_square_between(e.table, "a_com", 6, 12));
  const double et = std::sqrt(mean_square_between(e.table, "e_thetadd", 6, 12)),
               th = std::sqrt(mean_square_between(e.table, "theta_ddot", 6, 12));
  std::printf("one-step error rms: x_c'' %.3g of %.3g m/s^2, theta'' %.3g of %.3g rad/s^2\n", ex, x, et, th);
  EXPECT_LT(ex, 0.06 * x);  // 4%; without the rail input about 8%
  EXPECT_LT(et, 0.06 * th);
}

ENGINE_TEST(OnlineIdentification, RecoversItsPredictionErrorAfterALightToHeavyLoadChange) {
  const Experiment e = prbs_run(20, 10);
  const double before = mean_square_between(e.table, "e_xdd", 6, 10),
               just_after = mean_square_between(e.table, "e_xdd", 10, 10.5),
               later = mean_square_between(e.table, "e_xdd", 15, 20);
  std::printf("x_c'' one-step error rms: %.3g before, %.3g in the 0.5 s after, %.3g from 5 s after\n",
              std::sqrt(before), std::sqrt(just_after), std::sqrt(later));
  EXPECT_GT(just_after, 2 * before);  // the change shows
  EXPECT_LT(later, 1.3 * before);     // and the estimate has followed it within 5 s
  // an estimator without forgetting (a memory of 1000 s) keeps the light car's model
  OnlineIdentifierOptions slow;
  slow.memory_s = 1000;
  const double later_slow = mean_square_between(prbs_run(20, 10, slow).table, "e_xdd", 15, 20);
  std::printf("  without forgetting: %.3g from 5 s after\n", std::sqrt(later_slow));
  EXPECT_GT(later_slow, 2 * later);
}

ENGINE_TEST(OnlineIdentification, TheRailFromTheMapIsWhatMakesItPredict) {
  // a passive car, moved by the rail alone: with the map read at another stretch
  // of rail (0.1 s off, 0.4 m at 4 m/s) the rail is, in effect, unmeasured
  const Experiment good = watch(std::make_unique<PassiveController>(), 12, -1);
  const Experiment off = watch(std::make_unique<PassiveController>(), 12, -1, {}, {0.1, 0, 1});
  const double eg = std::sqrt(mean_square_between(good.table, "e_xdd", 6, 12)),
               eo = std::sqrt(mean_square_between(off.table, "e_xdd", 6, 12));
  const double x = std::sqrt(mean_square_between(good.table, "a_com", 6, 12));
  std::printf("passive car, x_c'' %.3g m/s^2 rms: one-step error %.3g with the map, %.3g with it 0.1 s off\n", x, eg,
              eo);
  EXPECT_LT(eg, 0.15 * x);
  EXPECT_LT(eg, 0.6 * eo);  // about half
}

ENGINE_TEST(OnlineIdentification, ASecondRunRepeatsTheFirst) {
  // the host resets its controller before a run: nothing of the first run is left
  const EngineModel e = EngineModel::load("");
  const auto rail = test::rail_for(e, 3, 2);
  OnlineIdentifier id(prbs(), 1e-3, e.parameters().floor_height);
  SimulationOptions o;
  o.duration_s = 3;
  o.extra.push_back({"e_xdd", [&id] { return id.prediction_error()(1); }});
  const Table first = simulate_engine(e, &id, *rail, o), second = simulate_engine(e, &id, *rail, o);
  EXPECT_EQ(first.column("e_xdd"), second.column("e_xdd"));
  EXPECT_NE(first.column("e_xdd").back(), 0.0);
}

// PRBS excitation that also keeps every measurement it was given
class RecordingPrbs final : public Controller {
 public:
  std::string name() const override { return "recording-prbs"; }
  std::string sensors_used() const override { return "none"; }
  void reset() override {
    prbs_.reset();
    seen.clear();
  }
  void compute(const Measurement& y, Forces& u) override {
    seen.push_back(y);
    prbs_.compute(y, u);
  }
  std::vector<Measurement> seen;

 private:
  ExcitationController prbs_{ExcitationController::Kind::Prbs, 100, 11};
};

ENGINE_TEST(OnlineIdentification, StartedFromZeroItReachesTheBatchLeastSquaresOfWhatItSaw) {
  // the same data, by another route: block means and the first block row's
  // regressor rebuilt here from the recorded measurements, solved by QR
  const EngineModel e = EngineModel::load("");
  const auto rail = test::rail_for(e, 8, 3);
  auto inner = std::make_unique<RecordingPrbs>();
  RecordingPrbs* rec = inner.get();
  OnlineIdentifierOptions o;
  o.memory_s = 1e9;    // no forgetting
  o.initial_p = 1e10;  // and next to no prior
  o.max_trace = 1e14;
  OnlineIdentifier id(std::move(inner), 1e-3, e.parameters().floor_height, o);
  SimulationOptions so;
  so.duration_s = 8;
  so.host.rail_map = {0, 0, 1};
  simulate_engine(e, &id, *rail, so);
  using O = OnlineIdentifier;
  const int p = o.p, nf = O::kInputs, ny = O::kOutputs, nb = static_cast<int>(rec->seen.size()) / o.decimation;
  const double g = kGravity, hf = e.parameters().floor_height;
  Eigen::MatrixXd F(nb, nf), Y(nb, ny);
  F.setZero(), Y.setZero();
  for (int b = 0; b < nb; ++b)
    for (int k = b * o.decimation; k < (b + 1) * o.decimation; ++k) {
      const Measurement& y = rec->seen[k];
      for (int i = 0; i < 4; ++i) {
        F(b, i) += y.force[i] / O::kForceScale / o.decimation;
        F(b, 4 + i) += y.rail_map[i] / O::kRailScale / o.decimation;
      }
      Y(b, 0) += y.theta / O::kOutputScale[0] / o.decimation;
      Y(b, 1) += (y.a_com + g * y.theta) / O::kOutputScale[1] / o.decimation;
      Y(b, 2) += (y.a_floor - y.a_com) / hf / O::kOutputScale[2] / o.decimation;
    }
  Eigen::MatrixXd Phi(nb - p, id.regressors()), T(nb - p, ny);
  for (int k = p; k < nb; ++k) {
    for (int j = 0; j < p; ++j) {
      Phi.block(k - p, j * nf, 1, nf) = F.row(k - p + j);
      Phi.block(k - p, p * nf + j * ny, 1, ny) = Y.row(k - p + j);
    }
    Phi.block(k - p, p * (nf + ny), 1, nf) = F.row(k);
    T.row(k - p) = Y.row(k);
  }
  ASSERT_EQ(id.updates(), nb - p);
  const Eigen::MatrixXd batch = Phi.colPivHouseholderQr().solve(T);
  // the two fits of the data agree (the parameters themselves are poorly fixed along weakly excited directions)
  const double diff = (Phi * (id.theta() - batch)).norm(), size = (Phi * batch).norm();
  const double resid_batch = (T - Phi * batch).norm(), resid_rls = (T - Phi * id.theta()).norm();
  std::printf("fit difference %.2e of %.2e; residual %.4e batch, %.4e online\n", diff, size, resid_batch, resid_rls);
  EXPECT_LT(diff, 1e-5 * size);  // 2e-7 measured
  EXPECT_LT(resid_rls, 1.001 * resid_batch);
}

ENGINE_TEST(OnlineIdentification, RefusesWhatItCannotUse) {
  OnlineIdentifierOptions bad_p;
  bad_p.p = 0;
  EXPECT_THROW(OnlineIdentifier(prbs(), 1e-3, -1.2, bad_p), std::invalid_argument);
  OnlineIdentifierOptions short_memory;
  short_memory.memory_s = 0.004;  // below the 5 ms sample time
  EXPECT_THROW(OnlineIdentifier(prbs(), 1e-3, -1.2, short_memory), std::invalid_argument);
  EXPECT_THROW(OnlineIdentifier(nullptr, 1e-3, -1.2), std::invalid_argument);
  EXPECT_THROW(OnlineIdentifier(prbs(), 1e-3, 0.0), std::invalid_argument);
  const OnlineIdentifier ok(prbs(), 1e-3, -1.2);
  EXPECT_TRUE(ok.uses_rail_map());  // the host fills the map for it
  EXPECT_EQ(ok.name(), "excitation-prbs");
  EXPECT_NEAR(ok.forgetting_factor(), 1 - 0.005 / 2.5, 1e-15);
  EXPECT_EQ(ok.regressors(), 4 * 11 + 8);
}

}  // namespace
}  // namespace elevsim
