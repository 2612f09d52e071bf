#pragma once
// A trip of the car from one end of the shaft to the other on a jerk-limited
// (S-curve) speed profile: jerk J, acceleration A, rated speed V. The motion
// has seven phases of constant jerk,
//   +J (t_j), 0 (t_a), -J (t_j), cruise at v_p (t_c), -J (t_j), 0 (t_a), +J (t_j),
// with t_j = a_p / J, t_a = v_p / a_p - a_p / J. A trip too short to reach V
// (or A) peaks at a lower v_p (a_p) and has t_c = 0 (t_a = 0). Closed forms:
//   accelerating from rest to v_p covers v_p T_acc / 2, T_acc = v_p / a_p + a_p / J,
//   a_p = min(A, sqrt(v_p J)), and the trip time is T = H / v_p + T_acc.
// The car stands `dwell` seconds at the landing before and after the motion.
// z is the height of the car's centre of mass above its position at the bottom
// landing (m, up), so an up trip runs z: 0 -> H and a down trip z: H -> 0.
// Pure C++ (no engine): the plugin plays the rails back along it.

#include <string>

namespace elevsim {

enum class TripDirection { up, down };

struct TripSpec {
  double height_m = 0;           // H: travel between the two landings (m)
  double speed_mps = 0;          // V: rated speed (m/s)
  double acceleration_mps2 = 0;  // A: acceleration limit (m/s^2)
  double jerk_mps3 = 0;          // J: jerk limit (m/s^3)
  TripDirection direction = TripDirection::up;
  double dwell_s = 0;  // standstill before and after the motion (s)

  // empty when valid, else the first bad field with its key and unit
  std::string validate() const;
};

// "height=H,speed=V,acceleration=A,jerk=J[,direction=up|down][,dwell=S]".
// Throws std::invalid_argument naming the key and its unit.
TripSpec parse_trip_spec(const std::string& text);
// the grammar and units, for help texts
extern const char* const kTripSpecHelp;

struct TripState {
  double z = 0;     // height of the car's centre of mass (m)
  double v = 0;     // vertical speed dz/dt (m/s)
  double a = 0;     // vertical acceleration (m/s^2)
  double jerk = 0;  // da/dt (m/s^3)
};

class TripProfile {
 public:
  // throws std::invalid_argument on an invalid spec
  explicit TripProfile(const TripSpec& spec);

  TripState at(double t) const;  // t from the start of the record (s); no allocation

  const TripSpec& spec() const { return spec_; }
  double duration_s() const { return 2 * spec_.dwell_s + motion_s_; }  // record length (s)
  double motion_start_s() const { return spec_.dwell_s; }
  double motion_end_s() const { return spec_.dwell_s + motion_s_; }
  // the constant-speed region (equal when the trip never cruises)
  double cruise_start_s() const { return spec_.dwell_s + t_acc_; }
  double cruise_end_s() const { return spec_.dwell_s + t_acc_ + t_c_; }
  double motion_time_s() const { return motion_s_; }      // T
  double peak_speed_mps() const { return v_p_; }          // v_p <= V
  double peak_acceleration_mps2() const { return a_p_; }  // a_p <= A
  bool reaches_rated_speed() const { return t_c_ > 0; }
  double start_height_m() const;
  double end_height_m() const;

 private:
  TripSpec spec_;
  double v_p_ = 0, a_p_ = 0;  // peak speed and acceleration
  double t_j_ = 0, t_a_ = 0, t_c_ = 0, t_acc_ = 0, motion_s_ = 0;
  // start of each of the seven phases: time from motion start, distance, speed,
  // acceleration (of the travelled distance s, always positive)
  double t0_[8]{}, s0_[7]{}, v0_[7]{}, a0_[7]{}, j_[7]{};
};

}  // namespace elevsim
