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
  per_knot_ = static_cast<double>(n - 1) / (s_.back() - s_.front());
}

// The generated rails have evenly spaced knots, so the segment is guessed from
// s and then checked against the knots (a rounded guess is one off at most);
// knots spaced otherwise fall back to a binary search. Either way the segment is
// the one std::upper_bound finds.
size_t HermiteSpline::segment(double s) const {
  const size_t last = s_.size() - 2;
  const double guess = (s - s_.front()) * per_knot_;
  size_t i = guess < static_cast<double>(last) ? static_cast<size_t>(guess) : last;
  if (s < s_[i])
    --i;  // i > 0: s >= front
  else if (s >= s_[i + 1])
    ++i;  // i + 1 <= last: s < back
  if (s < s_[i] || s >= s_[i + 1]) i = std::upper_bound(s_.begin(), s_.end(), s) - s_.begin() - 1;
  return i;
}

HermiteSpline::Weights HermiteSpline::weights(double s) const {
  Weights w;
  if (s < s_.front()) {
    w.outside = -1;
    return w;
  }
  if (s >= s_.back()) {
    w.outside = 1;
    return w;
  }
  w.i = segment(s);
  w.h = s_[w.i + 1] - s_[w.i];
  const double u = (s - s_[w.i]) / w.h;
  const double u2 = u * u, u3 = u2 * u;
  w.h00 = 2 * u3 - 3 * u2 + 1;
  w.h10 = u3 - 2 * u2 + u;
  w.h01 = -2 * u3 + 3 * u2;
  w.h11 = u3 - u2;
  w.dh00 = 6 * u2 - 6 * u;  // the weights' derivatives in u
  w.dh10 = 3 * u2 - 4 * u + 1;
  w.dh01 = -6 * u2 + 6 * u;
  w.dh11 = 3 * u2 - 2 * u;
  return w;
}

}  // namespace elevsim
