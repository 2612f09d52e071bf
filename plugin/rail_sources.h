#pragma once
// The concrete rail excitations behind make_rail() (plugin/rail_profile.h).

#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "plugin/rail_profile.h"

namespace elevsim {

using TermParams = std::map<std::string, double>;

// a --rail spec's terms, split at '+' (a csv:FILE spec is one term, its name
// may hold '+'); throws InputError for an empty spec
std::vector<std::string> rail_spec_terms(const std::string& spec);
// a rail specification read as make_rail reads it, without building the rail
// (a csv: file only checked readable); an InputError naming {spec}
void check_rail_spec(const std::string& spec);

// four signals of time, one per roller
class TimeSignalRail final : public RailExcitation {
 public:
  TimeSignalRail(std::array<HermiteSpline, 4> x, std::string what);
  void at(double t, RailSample& out) const override;
  std::string describe() const override { return what_; }

 private:
  std::array<HermiteSpline, 4> x_;
  std::string what_;
  bool same_knots_;  // the four signals sampled at the same times: one segment and basis for all
};

// one spatial profile per rail (left carries rollers 1, 2; right carries 3, 4),
// swept by the car: roller i is at height s0 + v t + h_i
class SpatialRail final : public RailExcitation {
 public:
  SpatialRail(HermiteSpline left, HermiteSpline right, double s0, const RailContext& ctx, std::string what)
      : rail_{std::move(left), std::move(right)}, s0_(s0), v_(ctx.speed_mps), h_(ctx.h), what_(std::move(what)) {}
  void at(double t, RailSample& out) const override;
  std::string describe() const override { return what_; }
  // the profile of rail r (0 left, 1 right) over profile height s (m), and the
  // profile height of the car's centre of mass at t = 0 (the shaft map reads these)
  const HermiteSpline& profile(int r) const { return rail_[r]; }
  double start_height() const { return s0_; }
  // heights of the rail joints on rail r (profile heights, m), when the profile has joints
  const std::vector<double>& joints(int r) const { return joints_[r]; }
  void set_joints(std::array<std::vector<double>, 2> joints) { joints_ = std::move(joints); }

 private:
  std::array<HermiteSpline, 2> rail_;
  std::array<std::vector<double>, 2> joints_;
  double s0_, v_;
  std::array<double, 4> h_;
  std::string what_;
};

class SumRail final : public RailExcitation {
 public:
  explicit SumRail(std::vector<std::unique_ptr<RailExcitation>> terms) : terms_(std::move(terms)) {}
  void at(double t, RailSample& out) const override;
  std::string describe() const override;

 private:
  std::vector<std::unique_ptr<RailExcitation>> terms_;
};

class NoRail final : public RailExcitation {
 public:
  void at(double, RailSample& out) const override { out = RailSample{}; }
  std::string describe() const override { return "none (straight rails)"; }
};

// standard normal deviates by Box-Muller on mt19937_64: the same seed gives the
// same numbers with any standard library
class GaussianSource {
 public:
  explicit GaussianSource(uint64_t seed) : rng_(seed) {}
  double next();
  double uniform();  // [0, 1)

 private:
  std::mt19937_64 rng_;
  bool have_spare_ = false;
  double spare_ = 0;
};

// heights covered by spatial profiles: from below the bottom roller at t = 0
// to above the top roller at t = duration
struct SpatialSpan {
  double s0;      // car COM height at t = 0 (m)
  double lo, hi;  // profile must cover [lo, hi] (m)
};
SpatialSpan spatial_span(const RailContext& ctx);

std::unique_ptr<RailExcitation> make_white(const TermParams& p, const RailContext& ctx, uint64_t seed);
std::unique_ptr<RailExcitation> make_psd(const TermParams& p, const RailContext& ctx, uint64_t seed);
std::unique_ptr<RailExcitation> make_joints(const TermParams& p, const RailContext& ctx, uint64_t seed);
std::unique_ptr<RailExcitation> make_csv_rail(const std::string& file, const RailContext& ctx);

}  // namespace elevsim

namespace elevsim {

// another excitation scaled by a constant (amplitude studies)
class ScaledRail final : public RailExcitation {
 public:
  ScaledRail(const RailExcitation& base, double scale) : base_(base), scale_(scale) {}
  void at(double t, RailSample& out) const override {
    base_.at(t, out);
    for (int i = 0; i < 4; ++i) {
      out.x[i] *= scale_;
      out.v[i] *= scale_;
    }
  }
  std::string describe() const override { return std::to_string(scale_) + " x (" + base_.describe() + ")"; }

 private:
  const RailExcitation& base_;
  double scale_;
};

}  // namespace elevsim
