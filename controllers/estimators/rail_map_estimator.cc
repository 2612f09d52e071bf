#include "controllers/estimators/rail_map_estimator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace elevsim {

namespace {

constexpr double kG = 9.81;  // m/s^2, as the engine model's gravity

// central differences (one-sided at the ends)
std::vector<double> derivative(const std::vector<double>& x, double dt) {
  const size_t n = x.size();
  std::vector<double> d(n, 0.0);
  if (n < 3) return d;
  for (size_t k = 1; k + 1 < n; ++k) d[k] = (x[k + 1] - x[k - 1]) / (2 * dt);
  d[0] = (x[1] - x[0]) / dt;
  d[n - 1] = (x[n - 1] - x[n - 2]) / dt;
  return d;
}

}  // namespace

RailMapEstimate estimate_rail_map(const TripMeasurements& m, const CarParameters& p, double ds, double min_speed_mps) {
  const size_t n = m.z.size();
  if (!(m.dt > 0) || n < 3 || m.v_z.size() != n || m.accel.size() != n || m.theta.size() != n)
    throw std::invalid_argument("estimate_rail_map: z, v_z, accel and theta need one value per sample");
  for (int i = 0; i < 4; ++i)
    if (m.gap[i].size() != n || m.force[i].size() != n)
      throw std::invalid_argument("estimate_rail_map: gap and force need one value per sample");
  // x_c from the accelerometer: x_c'' = a + g sin(theta), integrated from rest (trapezoid)
  std::vector<double> xc(n, 0.0);
  double v = 0;
  for (size_t k = 1; k < n; ++k) {
    const double a0 = m.accel[k - 1] + kG * std::sin(m.theta[k - 1]);
    const double a1 = m.accel[k] + kG * std::sin(m.theta[k]);
    const double v1 = v + 0.5 * (a0 + a1) * m.dt;
    xc[k] = xc[k - 1] + 0.5 * (v + v1) * m.dt;
    v = v1;
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double z : m.z) lo = std::min(lo, z), hi = std::max(hi, z);
  const double hmin = *std::min_element(p.h.begin(), p.h.end()), hmax = *std::max_element(p.h.begin(), p.h.end());
  RailMapEstimate e;
  e.ds = ds;
  e.s0 = std::floor((lo + hmin) / ds) * ds;
  const size_t cells = static_cast<size_t>(std::ceil((hi + hmax - e.s0) / ds)) + 1;
  std::array<std::vector<double>, 2> sum{std::vector<double>(cells, 0.0), std::vector<double>(cells, 0.0)};
  std::array<std::vector<int>, 2> count{std::vector<int>(cells, 0), std::vector<int>(cells, 0)};
  for (int i = 0; i < 4; ++i) {
    std::vector<double> x(n);
    for (size_t k = 0; k < n; ++k) x[k] = xc[k] + p.h[i] * m.theta[k] + m.gap[i][k];
    const std::vector<double> xd = derivative(x, m.dt), xdd = derivative(xd, m.dt), ed = derivative(m.gap[i], m.dt);
    // k_2 x_r + c_2 x_r' = y k_2: backward Euler of the contact's first-order lag tau = c_2 / k_2
    const double tau = p.c2[i] / p.k2[i];
    double xr = 0;
    for (size_t k = 0; k < n; ++k) {
      const double contact = p.m_r[i] * xdd[k] + p.k1[i] * m.gap[i][k] + p.c1[i] * ed[k] + m.force[i][k];
      const double y = x[k] + (contact + p.c2[i] * xd[k]) / p.k2[i];
      xr = k == 0 ? y : (tau / m.dt * xr + y) / (1 + tau / m.dt);
      if (std::abs(m.v_z[k]) < min_speed_mps) continue;
      const long cell = std::lround((m.z[k] + p.h[i] - e.s0) / ds);
      if (cell < 0 || cell >= static_cast<long>(cells)) continue;
      sum[i < 2 ? 0 : 1][cell] += xr;
      ++count[i < 2 ? 0 : 1][cell];
    }
  }
  for (int r = 0; r < 2; ++r) {
    e.rail[r].resize(cells);
    for (size_t c = 0; c < cells; ++c)
      e.rail[r][c] = count[r][c] ? sum[r][c] / count[r][c] : std::numeric_limits<double>::quiet_NaN();
  }
  return e;
}

}  // namespace elevsim
