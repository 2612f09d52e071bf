// Batch identification time against the number of samples and the horizon p.

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>

#include "controllers/identification/lifted_identification.h"
#include "controllers/identification/online_identifier.h"
#include "controllers/identification/recursive_least_squares.h"
#include "controllers/laws/passive_controller.h"
#include "controllers/model/car_state_space.h"
#include "controllers/model/discretization.h"
#include "plugin/engine_model.h"

namespace {

// the analytic car at 5 ms under random forces and rail displacements (8
// inputs), paper outputs, with white output noise
struct Data {
  Eigen::MatrixXd F, Y;
};
Data record(long samples) {
  const auto engine = elevsim::EngineModel::load("");
  const auto ss = elevsim::make_state_space(engine.parameters());
  Eigen::MatrixXd B(12, 8);
  B << ss.B_u, ss.B_rail.leftCols(4);
  const auto z = elevsim::discretize_zoh(ss.A, B, 0.005);
  Eigen::MatrixXd D(4, 8);
  D << ss.D_u, ss.D_rail.leftCols(4);
  std::mt19937_64 g(1);
  std::normal_distribution<double> n(0, 1);
  Data d{Eigen::MatrixXd(samples, 8), Eigen::MatrixXd(samples, 4)};
  Eigen::VectorXd x = Eigen::VectorXd::Zero(12), f(8);
  for (long k = 0; k < samples; ++k) {
    for (int i = 0; i < 4; ++i) {
      f(i) = 100 * n(g);
      f(4 + i) = 1e-4 * n(g);
    }
    d.F.row(k) = f.transpose();
    d.Y.row(k) = (ss.C * x + D * f).transpose() + 1e-4 * Eigen::RowVector4d::Random();
    x = z.Ad * x + z.Bd * f;
  }
  return d;
}

const std::vector<std::string> kNames = {"u1", "u2", "u3", "u4", "xr1", "xr2", "xr3", "xr4"};

// the paper's Eq. (15): args = samples, p
void BM_IdentifyEq15(benchmark::State& state) {
  const Data d = record(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(elevsim::identify_lifted_ls(d.F, d.Y, kNames, {static_cast<int>(state.range(1)), 0.0}));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_IdentifyEq15)
    ->Args({6000, 2})
    ->Args({12000, 2})
    ->Args({12000, 6})
    ->Args({24000, 6})
    ->Unit(benchmark::kMillisecond);

// PO-MOESP + output-error refit: args = samples
void BM_IdentifySubspace(benchmark::State& state) {
  const Data d = record(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(elevsim::identify_realisation(d.F, d.Y, 0.005, kNames, {}));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_IdentifySubspace)->Arg(6000)->Arg(12000)->Arg(24000)->Unit(benchmark::kMillisecond);

}  // namespace

namespace {

// one RLS update for the lifted model's first block row at p = 2 (8 inputs,
// 4 outputs: 2*8 + 2*4 + 8 = 32 regressors) and p = 6 (80 regressors)
void BM_RlsUpdate(benchmark::State& state) {
  const int nr = static_cast<int>(state.range(0));
  elevsim::RecursiveLeastSquares rls(nr, 4);
  const Eigen::VectorXd phi = Eigen::VectorXd::Random(nr), y = Eigen::VectorXd::Random(4);
  for (auto _ : state) {
    rls.update(phi, y);
    benchmark::DoNotOptimize(rls.theta().data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RlsUpdate)->Arg(32)->Arg(80);

// one control tick of the online identification (elevsim run --online-id on)
// at p = 4 (52 regressors), watching a passive car: the block means every
// tick and, with decimation 5 (5 ms at 1 kHz), one RLS update in five ticks;
// decimation 1 updates every tick
void BM_OnlineIdentifierTick(benchmark::State& state) {
  elevsim::OnlineIdentifierOptions o;
  o.decimation = static_cast<int>(state.range(0));
  elevsim::OnlineIdentifier id(std::make_unique<elevsim::PassiveController>(), 1e-3, -1.2, o);
  elevsim::Measurement y;
  elevsim::Forces u{};
  long k = 0;
  for (auto _ : state) {
    ++k;
    y.a_com = 0.01 * std::sin(0.05 * k), y.force[0] = 10 * std::cos(0.03 * k), y.rail_map[0] = 1e-4 * std::sin(0.1 * k);
    id.compute(y, u);
    benchmark::DoNotOptimize(id.prediction_error().data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_OnlineIdentifierTick)->Arg(5)->Arg(1);

}  // namespace
