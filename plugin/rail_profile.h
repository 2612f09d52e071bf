#pragma once
// Rail-profile excitation: the rail displacement x_ri and velocity v_ri seen by
// each guide-shoe roller i at time t. Played back into the engine by the rail
// actuators (plugin/controller_host.cc) and into the analytic model as inputs.
// No MuJoCo here: generators and playback are plain functions of time.
//
// Grammar of --rail SPEC (terms are summed):
//   SPEC := TERM ('+' TERM)*
//   TERM := white[:rms=M,fmin=HZ,fmax=HZ]         band-limited Gaussian white noise,
//                                                 independent at each roller (paper sec. 5)
//         | psd[:rms=M,lmin=M,lmax=M,slope=W]    spatial random profile per rail, PSD ~ n^-W
//                                                 between wavelengths lmin..lmax, swept at --speed
//         | joints[:length=M,step=M,kink=RAD,blend=M,kink_mean=RAD]  rail joints every `length` metres
//                                                 (kinks kink_mean +- kink; kink_mean 0 by default)
//         | csv:FILE                              measured profile: height, left, right (m)
//         | none                                  straight rails

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace elevsim {

struct RailSample {
  std::array<double, 4> x{};  // rail displacement at rollers 1..4 (m)
  std::array<double, 4> v{};  // rail velocity at rollers 1..4 (m/s)
};

struct RailContext {
  double duration_s = 30;                         // the excitation must cover [0, duration_s]
  double speed_mps = 4;                           // car speed along the rails (m/s)
  std::array<double, 4> h{2.0, -1.5, 2.0, -1.5};  // roller heights above the car COM (m)
  uint64_t seed = 1;
};

class RailExcitation {
 public:
  virtual ~RailExcitation() = default;
  virtual void at(double t, RailSample& out) const = 0;  // thread-safe, no allocation
  virtual std::string describe() const = 0;
};

// default rms of `white`, calibrated so that the passive light-load car meets
// the paper's Table 3 passive row (acceleration RMS 0.027 m/s^2); see README
inline constexpr double kDefaultWhiteRms = 1.9e-4;

// Throws InputError with the offending term or file on a bad specification.
// the fastest car a rail is played at (m/s): the fastest lifts run at about 21 m/s
inline constexpr double kMaxCarSpeed_mps = 30;

std::unique_ptr<RailExcitation> make_rail(const std::string& spec, const RailContext& ctx);

// cubic Hermite interpolation on increasing knots, slopes by three-point
// finite differences (exact for quadratics); value and derivative
class HermiteSpline {
 public:
  HermiteSpline() = default;
  HermiteSpline(std::vector<double> knots, std::vector<double> values);
  void eval(double s, double& value, double& slope) const { eval(weights(s), value, slope); }
  double front() const { return s_.front(); }
  double back() const { return s_.back(); }

  // the cubic's segment and basis weights at s, the same for every spline on
  // the same knots: computed once, they evaluate each (TimeSignalRail's rollers)
  struct Weights {
    int outside = 0;  // -1: before the first knot, 1: from the last on (the end value, slope 0)
    size_t i = 0;     // the segment
    double h = 0, h00 = 0, h10 = 0, h01 = 0, h11 = 0, dh00 = 0, dh10 = 0, dh01 = 0, dh11 = 0;
  };
  Weights weights(double s) const;
  void eval(const Weights& w, double& value, double& slope) const {
    if (w.outside) {
      value = w.outside < 0 ? y_.front() : y_.back();
      slope = 0;
      return;
    }
    const size_t i = w.i;
    value = w.h00 * y_[i] + w.h10 * w.h * d_[i] + w.h01 * y_[i + 1] + w.h11 * w.h * d_[i + 1];
    slope = (w.dh00 * y_[i] + w.dh01 * y_[i + 1]) / w.h + w.dh10 * d_[i] + w.dh11 * d_[i + 1];
  }
  bool same_knots(const HermiteSpline& other) const { return s_ == other.s_; }

 private:
  // the segment i with s_[i] <= s < s_[i+1], for s in [front, back)
  size_t segment(double s) const;

  std::vector<double> s_, y_, d_;
  double per_knot_ = 0;  // (n - 1) / (back - front): the segment of s on evenly spaced knots (1/m or 1/s)
};

}  // namespace elevsim
