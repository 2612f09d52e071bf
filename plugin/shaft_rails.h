#pragma once
// The shaft's rails as a map over height, and the rail excitation of a car
// that travels through it.
//
// A shaft of travel H holds two rails (left: rollers 1, 2; right: rollers 3, 4).
// Their profiles are made once per shaft from a --rail specification (psd,
// joints, csv:FILE, none and their sums; `white` is a signal in time, not a
// map, and is refused), seeded by the shaft's seed alone: the same shaft gives
// the same rails on every trip, up or down, at any speed.
//
// Heights are shaft heights z of the car's centre of mass (m, 0 at the bottom
// landing); roller i of a car at z reads the rail at z + h_i (h_1 = h_3 = l_1
// above the centre, h_2 = h_4 = -l_2 below). The map covers the rollers of a car
// anywhere in [0, H]. A measured csv:FILE puts the bottom roller of a car at
// the bottom landing on its first height, and must reach the top roller of a
// car at the top landing.
//
// HeightDrivenRail is a RailExcitation: at time t the car is at z(t) with speed
// v_z(t) (a TripProfile), and roller i sees x_ri = r(z + h_i) and
// v_ri = r'(z + h_i) v_z, so the excitation follows the speed.
// With a dwell, the rail's offsets are faded in over the first dwell by
// w(t) = (1 - cos(pi t / dwell)) / 2, slowly against the car's modes, so the
// car rests on its rollers in static equilibrium when the motion starts (a
// step onto the offsets at t = 0 would ring the lightly damped car for tens of
// seconds). From the motion's start on, w = 1.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "plugin/rail_profile.h"
#include "plugin/trip_profile.h"

namespace elevsim {

class SpatialRail;

// the default shaft of a trip: a random profile and joints every 5 m that kink
// the same way on average (docs/trips.md)
inline constexpr const char* kDefaultShaftRail = "psd+joints:kink_mean=2e-4";

struct ShaftContext {
  double height_m = 0;                            // H, travel between the landings (m)
  std::array<double, 4> h{2.0, -1.5, 2.0, -1.5};  // roller heights above the car's centre (m)
  uint64_t seed = 1;                              // the shaft's seed
};

class ShaftRails {
 public:
  ShaftRails(std::vector<std::unique_ptr<SpatialRail>> terms, const ShaftContext& ctx, std::string what);
  ~ShaftRails();

  // displacement x (m) and slope dx/dz of rail r (0 left, 1 right) at shaft height z (m); no allocation
  void at(int rail, double z, double& x, double& slope) const;
  double height_m() const { return ctx_.height_m; }
  const std::array<double, 4>& roller_heights() const { return ctx_.h; }
  // shaft heights of the rail joints on rail r (m, increasing), from the joints terms
  const std::vector<double>& joints(int rail) const { return joints_[rail]; }
  std::string describe() const { return what_; }

 private:
  std::vector<std::unique_ptr<SpatialRail>> terms_;
  ShaftContext ctx_;
  std::array<std::vector<double>, 2> joints_;
  std::string what_;
};

// Throws InputError naming the term or the file (a csv map shorter than the shaft).
std::shared_ptr<const ShaftRails> make_shaft_rails(const std::string& spec, const ShaftContext& ctx);

class HeightDrivenRail final : public RailExcitation {
 public:
  // throws std::invalid_argument when the trip is longer than the shaft
  HeightDrivenRail(std::shared_ptr<const ShaftRails> rails, TripProfile trip);
  void at(double t, RailSample& out) const override;  // thread-safe, no allocation
  std::string describe() const override;
  const TripProfile& trip() const { return trip_; }
  const ShaftRails& rails() const { return *rails_; }

 private:
  std::shared_ptr<const ShaftRails> rails_;
  TripProfile trip_;
};

// RailOptions::trip's text (--trip) as a TripSpec, errors as InputError("{trip}: ...") naming the key and unit
TripSpec parse_trip_flag(const std::string& text);

// the drop-in RailExcitation of a trip: the shaft of the trip's height made
// from `rail_spec` and seeded by `seed`, played back along the trip
std::unique_ptr<HeightDrivenRail> make_trip_rail(const std::string& rail_spec, const TripSpec& trip,
                                                 const std::array<double, 4>& h, uint64_t seed);

}  // namespace elevsim
