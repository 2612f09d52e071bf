#include "plugin/rail_sources.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace elevsim {

TimeSignalRail::TimeSignalRail(std::array<HermiteSpline, 4> x, std::string what)
    : x_(std::move(x)), what_(std::move(what)) {
  same_knots_ = x_[1].same_knots(x_[0]) && x_[2].same_knots(x_[0]) && x_[3].same_knots(x_[0]);
}

void TimeSignalRail::at(double t, RailSample& out) const {
  if (same_knots_) {
    const HermiteSpline::Weights w = x_[0].weights(t);
    for (int i = 0; i < 4; ++i) x_[i].eval(w, out.x[i], out.v[i]);
  } else {
    for (int i = 0; i < 4; ++i) x_[i].eval(t, out.x[i], out.v[i]);
  }
}

void SpatialRail::at(double t, RailSample& out) const {
  for (int i = 0; i < 4; ++i) {
    double slope;
    rail_[i < 2 ? 0 : 1].eval(s0_ + v_ * t + h_[i], out.x[i], slope);
    out.v[i] = slope * v_;  // d/dt r(s0 + v t + h_i) = v r'
  }
}

void SumRail::at(double t, RailSample& out) const {
  out = RailSample{};
  RailSample part;
  for (const auto& term : terms_) {
    term->at(t, part);
    for (int i = 0; i < 4; ++i) {
      out.x[i] += part.x[i];
      out.v[i] += part.v[i];
    }
  }
}

std::string SumRail::describe() const {
  std::string s;
  for (const auto& t : terms_) s += (s.empty() ? "" : " + ") + t->describe();
  return s;
}

double GaussianSource::next() {
  if (have_spare_) {
    have_spare_ = false;
    return spare_;
  }
  double u1;
  do u1 = uniform();
  while (u1 <= 0.0);
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(2 * std::numbers::pi * u2);
  have_spare_ = true;
  return r * std::cos(2 * std::numbers::pi * u2);
}

double GaussianSource::uniform() { return (rng_() >> 11) * 0x1.0p-53; }

SpatialSpan spatial_span(const RailContext& ctx) {
  const double hmin = *std::min_element(ctx.h.begin(), ctx.h.end());
  const double hmax = *std::max_element(ctx.h.begin(), ctx.h.end());
  SpatialSpan sp;
  sp.s0 = -hmin + 1.0;  // bottom roller 1 m above the start of the generated rail
  sp.lo = 0.0;
  sp.hi = sp.s0 + ctx.speed_mps * ctx.duration_s + hmax + 1.0;
  return sp;
}

}  // namespace elevsim
