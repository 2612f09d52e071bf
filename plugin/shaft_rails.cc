#include "plugin/shaft_rails.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "common/input_error.h"
#include "common/number_text.h"
#include "plugin/rail_sources.h"

namespace elevsim {

namespace {

// the generators name the sweep speed; a map of the shaft has none
std::string without_speed(std::string what) {
  const auto at = what.rfind(" at 1 m/s");
  if (at != std::string::npos && at + 9 == what.size()) what.erase(at);
  return what;
}

// a measured map: its first height is the bottom roller of a car at the bottom landing
std::unique_ptr<SpatialRail> csv_map(const std::string& file, const ShaftContext& ctx) {
  RailContext rc;
  rc.duration_s = 0;
  rc.speed_mps = 1;
  rc.h = ctx.h;
  std::unique_ptr<RailExcitation> r = make_csv_rail(file, rc);
  std::unique_ptr<SpatialRail> map(dynamic_cast<SpatialRail*>(r.release()));
  const double hmax = *std::max_element(ctx.h.begin(), ctx.h.end());
  const double hmin = *std::min_element(ctx.h.begin(), ctx.h.end());
  const double first = map->profile(0).front(), last = map->profile(0).back();
  const double need = map->start_height() + ctx.height_m + hmax;
  if (need > last)
    throw InputError(file + ": the rail map covers heights " + number_text(first) + " to " + number_text(last) +
                     " m (" + number_text(last - first) + " m of rail), but a shaft of " + number_text(ctx.height_m) +
                     " m needs " + number_text(ctx.height_m + hmax - hmin) +
                     " m (from the bottom roller at the bottom landing to the top " +
                     "roller at the top landing): up to " + number_text(need) + " m");
  return map;
}

}  // namespace

ShaftRails::ShaftRails(std::vector<std::unique_ptr<SpatialRail>> terms, const ShaftContext& ctx, std::string what)
    : terms_(std::move(terms)), ctx_(ctx), what_(std::move(what)) {
  for (const auto& t : terms_)
    for (int r = 0; r < 2; ++r)
      for (double s : t->joints(r)) joints_[r].push_back(s - t->start_height());
  for (auto& j : joints_) std::sort(j.begin(), j.end());
}

ShaftRails::~ShaftRails() = default;

void ShaftRails::at(int rail, double z, double& x, double& slope) const {
  x = 0;
  slope = 0;
  for (const auto& t : terms_) {
    double xv, sv;
    t->profile(rail).eval(z + t->start_height(), xv, sv);  // profile height s = z + s0
    x += xv;
    slope += sv;
  }
}

std::shared_ptr<const ShaftRails> make_shaft_rails(const std::string& spec, const ShaftContext& ctx) {
  if (!(ctx.height_m > 0)) throw InputError("the shaft's height must be positive (m)");
  const std::vector<std::string> terms = rail_spec_terms(spec);
  std::vector<std::unique_ptr<SpatialRail>> parts;
  std::string what;
  for (size_t k = 0; k < terms.size(); ++k) {
    const std::string& term = terms[k];
    std::unique_ptr<SpatialRail> part;
    if (term.rfind("csv:", 0) == 0) {
      if (term.size() == 4) throw InputError::about_fields("{spec} csv: needs a file name (csv:FILE)");
      part = csv_map(term.substr(4), ctx);
    } else {
      if (term.rfind("white", 0) == 0)
        throw InputError::about_fields("{spec} " + InputError::literal(term) +
                                       ": white noise is a signal in time at each roller, not a map of the "
                                       "shaft; a trip takes psd, joints, csv:FILE or none");
      // the generators cover the rollers of a car from 0 to H when swept at 1 m/s for H s
      RailContext rc;
      rc.duration_s = ctx.height_m;
      rc.speed_mps = 1;
      rc.h = ctx.h;
      rc.seed = ctx.seed * 1000 + k;  // each term its own stream, fixed by the shaft's seed
      std::unique_ptr<RailExcitation> r = make_rail(term, rc);
      auto* spatial = dynamic_cast<SpatialRail*>(r.get());
      if (!spatial) {  // none: straight rails add nothing
        what += (what.empty() ? "" : " + ") + r->describe();
        continue;
      }
      r.release();
      part.reset(spatial);
    }
    what += (what.empty() ? "" : " + ") + without_speed(part->describe());
    parts.push_back(std::move(part));
  }
  return std::make_shared<ShaftRails>(
      std::move(parts), ctx,
      "shaft of " + number_text(ctx.height_m) + " m (seed " + std::to_string(ctx.seed) + "): " + what);
}

HeightDrivenRail::HeightDrivenRail(std::shared_ptr<const ShaftRails> rails, TripProfile trip)
    : rails_(std::move(rails)), trip_(std::move(trip)) {
  if (trip_.spec().height_m > rails_->height_m() * (1 + 1e-12))
    throw std::invalid_argument("a trip of " + number_text(trip_.spec().height_m) + " m does not fit in a shaft of " +
                                number_text(rails_->height_m()) + " m");
}

void HeightDrivenRail::at(double t, RailSample& out) const {
  const TripState s = trip_.at(t);
  const auto& h = rails_->roller_heights();
  // the fade-in w(t) over the first dwell and its rate
  const double dwell = trip_.spec().dwell_s;
  double w = 1, w_rate = 0;
  if (dwell > 0 && t < dwell) {
    const double u = std::max(0.0, t) / dwell;
    w = 0.5 - 0.5 * std::cos(std::numbers::pi * u);
    w_rate = t > 0 ? 0.5 * std::numbers::pi / dwell * std::sin(std::numbers::pi * u) : 0.0;
  }
  for (int i = 0; i < 4; ++i) {
    double x, slope;
    rails_->at(i < 2 ? 0 : 1, s.z + h[i], x, slope);
    out.x[i] = w * x;
    out.v[i] = w * slope * s.v + w_rate * x;  // d/dt [w r(z(t) + h_i)] = w r' v_z + w' r
  }
}

std::string HeightDrivenRail::describe() const {
  const TripSpec& s = trip_.spec();
  return rails_->describe() + "; trip " + (s.direction == TripDirection::up ? "up " : "down ") +
         number_text(s.height_m) + " m, V " + number_text(s.speed_mps) + " m/s, A " + number_text(s.acceleration_mps2) +
         " m/s^2, J " + number_text(s.jerk_mps3) + " m/s^3";
}

TripSpec parse_trip_flag(const std::string& text) {
  try {
    return parse_trip_spec(text);
  } catch (const std::invalid_argument& e) {
    throw InputError::about_fields("{trip}: " + InputError::literal(e.what()));
  }
}

std::unique_ptr<HeightDrivenRail> make_trip_rail(const std::string& rail_spec, const TripSpec& trip,
                                                 const std::array<double, 4>& h, uint64_t seed) {
  ShaftContext c;
  c.height_m = trip.height_m;
  c.h = h;
  c.seed = seed;
  return std::make_unique<HeightDrivenRail>(make_shaft_rails(rail_spec, c), TripProfile(trip));
}

}  // namespace elevsim
