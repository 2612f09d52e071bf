#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <random>
#include <vector>

#include "controllers/identification/recursive_least_squares.h"
#include "controllers/model/car_state_space.h"
#include "controllers/model/discretization.h"
#include "tests/test_parameters.h"

// count heap allocations, to show that an RLS update (and a control step) makes
// none. Eigen allocates with malloc, operator new ends in malloc too: so malloc
// itself is counted, by interposing glibc's (the other allocation functions stay
// glibc's; calloc and realloc are counted as well).
std::atomic<long> g_allocations{0};  // also read by control_test.cc
#if defined(__SANITIZE_ADDRESS__)
// under AddressSanitizer malloc is the sanitizer's (an interposed one would
// bypass it); it tells a hook of each allocation, calloc and realloc included
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*)(const volatile void*, std::size_t),
                                                         void (*)(const volatile void*));
[[maybe_unused]] static const int g_allocation_hook = __sanitizer_install_malloc_and_free_hooks(
    [](const volatile void*, std::size_t) { g_allocations.fetch_add(1, std::memory_order_relaxed); },
    [](const volatile void*) {});
#else
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* malloc(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t m) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, m);
}
void* realloc(void* p, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
}
#endif

namespace elevsim {
namespace {

// the analytic car at 5 ms, PRBS forces in, paper outputs, optional switch to a
// heavier car at sample `switch_at`; returns regressors of the lifted model's
// first block row (p = 2) and targets, channels scaled by fixed nominal values
struct Regression {
  Eigen::MatrixXd Phi, T;
};
Regression record(long N, long switch_at, double noise) {
  const double dt = 0.005;
  CarParameters light = test::table2(), heavy = test::table2();
  heavy.m_c = 3000;
  heavy.I_c = 6072;
  const StateSpace a = make_state_space(light), b = make_state_space(heavy);
  const ZohSystem za = discretize_zoh(a.A, a.B_u, dt), zb = discretize_zoh(b.A, b.B_u, dt);
  const double ys[4] = {1e-5, 1e-5, 1e-2, 1e-2};  // nominal output scales
  std::mt19937_64 g(4);
  std::normal_distribution<double> nd(0, 1);
  Eigen::MatrixXd F(N, 4), Y(N, 4);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(12), u(4);
  for (long k = 0; k < N; ++k) {
    const bool h = k >= switch_at;
    if (k % 4 == 0)
      for (int i = 0; i < 4; ++i) u(i) = (g() & 1) ? 1.0 : -1.0;  // scaled force (x 100 N)
    const Eigen::VectorXd y = (h ? b : a).C * x + (h ? b : a).D_u * (100 * u);
    for (int o = 0; o < 4; ++o) Y(k, o) = y(o) / ys[o] + noise * nd(g);
    F.row(k) = u.transpose();
    x = (h ? zb : za).Ad * x + (h ? zb : za).Bd * (100 * u);
  }
  const int p = 2, nr = p * 4 + p * 4 + 4;
  Regression r{Eigen::MatrixXd(N - p, nr), Eigen::MatrixXd(N - p, 4)};
  for (long k = p; k < N; ++k) {
    r.Phi.row(k - p) << F.row(k - 2), F.row(k - 1), Y.row(k - 2), Y.row(k - 1), F.row(k);
    r.T.row(k - p) = Y.row(k);
  }
  return r;
}

TEST(RecursiveLeastSquares, ConvergesToTheBatchEstimate) {
  const Regression r = record(8000, 1 << 30, 0.05);
  RecursiveLeastSquares rls(r.Phi.cols(), 4, {1.0, 1e6, 1e12});
  for (long k = 0; k < r.Phi.rows(); ++k) rls.update(r.Phi.row(k).transpose(), r.T.row(k).transpose());
  const Eigen::MatrixXd batch = r.Phi.colPivHouseholderQr().solve(r.T);
  EXPECT_LT((rls.theta() - batch).norm() / batch.norm(), 1e-3);
}

TEST(RecursiveLeastSquares, UpdateAllocatesNothing) {
  const Regression r = record(200, 1 << 30, 0.05);
  RecursiveLeastSquares rls(r.Phi.cols(), 4);
  const Eigen::VectorXd phi = r.Phi.row(10).transpose(), y = r.T.row(10).transpose();
  const long before = g_allocations.load();
  for (int k = 0; k < 100; ++k) rls.update(phi, y);
  EXPECT_EQ(g_allocations.load(), before);
  // the counter does count
  auto probe = std::make_unique<std::vector<double>>(16);
  EXPECT_GT(g_allocations.load(), before);
}

TEST(RecursiveLeastSquares, TracksALightToHeavyLoadChange) {
  // 60 s light, then the rated load is added; lambda = 0.998 (memory 2.5 s).
  // Stated recovery: 10 s after the change the one-step prediction error is back
  // within 20% of its level before the change, and below that of an estimator
  // frozen at the change.
  const long change = 12000;
  const Regression r = record(24000, change, 0.05);
  RecursiveLeastSquares tracking(r.Phi.cols(), 4, {0.998, 1e4, 1e6});
  Eigen::MatrixXd frozen;
  auto window_rms = [&](const Eigen::MatrixXd& theta, long from, long to) {
    return std::sqrt((r.T.middleRows(from, to - from) - r.Phi.middleRows(from, to - from) * theta).squaredNorm() /
                     (to - from));
  };
  std::vector<double> err(r.Phi.rows());
  for (long k = 0; k < r.Phi.rows(); ++k) {
    if (k == change) frozen = tracking.theta();
    tracking.update(r.Phi.row(k).transpose(), r.T.row(k).transpose());
    err[k] = tracking.error().squaredNorm();
  }
  auto mean_err = [&](long from, long to) {
    double s = 0;
    for (long k = from; k < to; ++k) s += err[k];
    return std::sqrt(s / (to - from));
  };
  const double before = mean_err(change - 2000, change);     // 10 s before the change
  const double just_after = mean_err(change, change + 200);  // first second after
  const double recovered = mean_err(change + 2000, change + 4000);
  EXPECT_GT(just_after, 1.5 * before);
  EXPECT_LT(recovered, 1.2 * before);
  EXPECT_LT(window_rms(tracking.theta(), change + 2000, change + 4000),
            window_rms(frozen, change + 2000, change + 4000));
  EXPECT_LE(tracking.covariance_trace(), 1e6 * (1 + 1e-12));
}

}  // namespace
}  // namespace elevsim
