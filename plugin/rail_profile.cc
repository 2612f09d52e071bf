#include "plugin/rail_profile.h"

#include <algorithm>
#include <stdexcept>

namespace elevsim {

HermiteSpline::HermiteSpline(std::vector<double> knots, std::vector<double> values)
    : s_(std::move(knots)), y_(std::move(values)) {
  const size_t n = s_.size();
  if (n < 2 || y_.size() != n) throw std::invalid_argument("HermiteSpline: need >= 2 knots and matching values");
  d_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    if (i == 0) {
      d_[i] = (y_[1] - y_[0]) / (s_[1] - s_[0]);
    } else if (i == n - 1) {
      d_[i] = (y_[i] - y_[i - 1]) / (s_[i] - s_[i - 1]);
    } else {
      // derivative of the parabola through three (possibly non-uniform) knots
      const double h0 = s_[i] - s_[i - 1], h1 = s_[i + 1] - s_[i];
      d_[i] = (h0 * h0 * (y_[i + 1] - y_[i]) + h1 * h1 * (y_[i] - y_[i - 1])) / (h0 * h1 * (h0 + h1));
    }
  }
}

void HermiteSpline::eval(double s, double& value, double& slope) const {
  if (s < s_.front()) {
    value = y_.front();
    slope = 0;
    return;
  }
  if (s >= s_.back()) {
    value = y_.back();
    slope = 0;
    return;
  }
  const size_t i = std::upper_bound(s_.begin(), s_.end(), s) - s_.begin() - 1;
  const double h = s_[i + 1] - s_[i], u = (s - s_[i]) / h;
  const double u2 = u * u, u3 = u2 * u;
  const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
  value = h00 * y_[i] + h10 * h * d_[i] + h01 * y_[i + 1] + h11 * h * d_[i + 1];
  const double dh00 = 6 * u2 - 6 * u, dh10 = 3 * u2 - 4 * u + 1, dh01 = -6 * u2 + 6 * u, dh11 = 3 * u2 - 2 * u;
  slope = (dh00 * y_[i] + dh01 * y_[i + 1]) / h + dh10 * d_[i] + dh11 * d_[i + 1];
}

}  // namespace elevsim
