#include "plugin/trip_profile.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/number_text.h"

namespace elevsim {

const char* const kTripSpecHelp =
    "a trip from one landing to the other on a jerk-limited (S-curve) profile: "
    "height=H,speed=V,acceleration=A,jerk=J[,direction=up|down][,dwell=S] with H the travel (m), V the rated "
    "speed (m/s), A the acceleration limit (m/s^2), J the jerk limit (m/s^3), direction up (default) or down, "
    "dwell the standstill at each landing before and after the motion (s, default 0)";

namespace {

struct Key {
  const char* name;
  const char* unit;
  double TripSpec::*member;
  bool positive;  // else non-negative
};

const Key kKeys[] = {{"height", "m", &TripSpec::height_m, true},
                     {"speed", "m/s", &TripSpec::speed_mps, true},
                     {"acceleration", "m/s^2", &TripSpec::acceleration_mps2, true},
                     {"jerk", "m/s^3", &TripSpec::jerk_mps3, true},
                     {"dwell", "s", &TripSpec::dwell_s, false}};

}  // namespace

std::string TripSpec::validate() const {
  for (const Key& k : kKeys) {
    const double v = this->*k.member;
    if (!std::isfinite(v) || (k.positive ? !(v > 0) : !(v >= 0)))
      return std::string(k.name) + "=" + number_text(v) + " must be " + (k.positive ? "positive" : "non-negative") +
             " (" + k.unit + ")";
  }
  // physical ranges, which also keep the record in memory and the closed forms finite
  if (height_m > 1e4) return "height=" + number_text(height_m) + " is above 10000 (m)";
  if (speed_mps < 1e-3 || speed_mps > 100) return "speed=" + number_text(speed_mps) + " is outside 0.001..100 (m/s)";
  if (acceleration_mps2 < 1e-3 || acceleration_mps2 > 100)
    return "acceleration=" + number_text(acceleration_mps2) + " is outside 0.001..100 (m/s^2)";
  if (jerk_mps3 < 1e-3 || jerk_mps3 > 1000) return "jerk=" + number_text(jerk_mps3) + " is outside 0.001..1000 (m/s^3)";
  if (dwell_s > 3600) return "dwell=" + number_text(dwell_s) + " is above 3600 (s)";
  return "";
}

TripSpec parse_trip_spec(const std::string& text) {
  TripSpec spec;
  bool seen[5] = {}, direction_seen = false;
  if (!text.empty() && text.back() == ',') throw std::invalid_argument("an empty item (a comma at the end)");
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) throw std::invalid_argument("an empty item (two commas, or a comma at an end)");
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("'" + item + "' is not KEY=VALUE");
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    if (key == "direction") {
      if (direction_seen) throw std::invalid_argument("direction is given twice");
      direction_seen = true;
      if (value == "up")
        spec.direction = TripDirection::up;
      else if (value == "down")
        spec.direction = TripDirection::down;
      else
        throw std::invalid_argument("direction=" + value + ": must be up or down");
      continue;
    }
    int found = -1;
    for (int i = 0; i < 5; ++i)
      if (key == kKeys[i].name) found = i;
    if (found < 0)
      throw std::invalid_argument("unknown key '" + key +
                                  "' (keys: height (m), speed (m/s), acceleration (m/s^2), jerk (m/s^3), "
                                  "direction (up|down), dwell (s))");
    if (seen[found]) throw std::invalid_argument(key + " is given twice");
    double v = 0;
    size_t used = 0;
    try {
      v = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (value.empty() || used != value.size() || !std::isfinite(v))
      throw std::invalid_argument(key + "=" + value + " is not a number (" + kKeys[found].unit + ")");
    spec.*kKeys[found].member = v;
    seen[found] = true;
  }
  for (int i = 0; i < 4; ++i)
    if (!seen[i])
      throw std::invalid_argument(std::string("needs ") + kKeys[i].name + "=" + "VALUE (" + kKeys[i].unit + ")");
  if (const std::string e = spec.validate(); !e.empty()) throw std::invalid_argument(e);
  const TripProfile p(spec);
  if (!(p.motion_time_s() <= 3600))
    throw std::invalid_argument("the trip would take " + number_text(p.motion_time_s()) +
                                " s (at most 3600 s): raise speed, acceleration or jerk, or lower height");
  return spec;
}

TripProfile::TripProfile(const TripSpec& spec) : spec_(spec) {
  if (const std::string e = spec.validate(); !e.empty()) throw std::invalid_argument("trip: " + e);
  const double D = spec.height_m, V = spec.speed_mps, A = spec.acceleration_mps2, J = spec.jerk_mps3;
  // time to accelerate from rest to v (peak acceleration min(A, sqrt(v J)))
  const auto t_acc = [&](double v) {
    const double a = std::min(A, std::sqrt(v * J));
    return v / a + a / J;
  };
  if (V * t_acc(V) <= D) {
    v_p_ = V;  // reaches the rated speed
  } else if (D >= 2 * A * A * A / (J * J)) {
    // reaches A but not V: v^2 / A + v A / J = D
    v_p_ = 0.5 * A * (-A / J + std::sqrt(A * A / (J * J) + 4 * D / A));
  } else {
    // reaches neither: 2 v sqrt(v / J) = D
    v_p_ = std::cbrt(D * D * J / 4);
  }
  a_p_ = std::min(A, std::sqrt(v_p_ * J));
  t_j_ = a_p_ / J;
  t_a_ = std::max(0.0, v_p_ / a_p_ - a_p_ / J);
  t_acc_ = 2 * t_j_ + t_a_;
  t_c_ = std::max(0.0, (D - v_p_ * t_acc_) / v_p_);
  motion_s_ = 2 * t_acc_ + t_c_;
  // the seven phases, integrated exactly (cubic in time within each)
  const double dur[7] = {t_j_, t_a_, t_j_, t_c_, t_j_, t_a_, t_j_};
  const double jerk[7] = {J, 0, -J, 0, -J, 0, J};
  double t = 0, s = 0, v = 0, a = 0;
  for (int k = 0; k < 7; ++k) {
    t0_[k] = t;
    s0_[k] = s;
    v0_[k] = v;
    a0_[k] = a;
    j_[k] = jerk[k];
    const double h = dur[k];
    s += v * h + a * h * h / 2 + jerk[k] * h * h * h / 6;
    v += a * h + jerk[k] * h * h / 2;
    a += jerk[k] * h;
    t += h;
  }
  t0_[7] = t;
}

double TripProfile::start_height_m() const { return spec_.direction == TripDirection::up ? 0 : spec_.height_m; }
double TripProfile::end_height_m() const { return spec_.direction == TripDirection::up ? spec_.height_m : 0; }

TripState TripProfile::at(double t) const {
  const double sign = spec_.direction == TripDirection::up ? 1 : -1;
  const double tm = t - spec_.dwell_s;  // time into the motion
  TripState st;
  if (tm <= 0) {
    st.z = start_height_m();
    return st;
  }
  if (tm >= motion_s_) {
    st.z = end_height_m();
    return st;
  }
  int k = 6;
  while (k > 0 && tm < t0_[k]) --k;
  const double h = tm - t0_[k];
  const double s = s0_[k] + v0_[k] * h + a0_[k] * h * h / 2 + j_[k] * h * h * h / 6;
  st.z = start_height_m() + sign * s;
  st.v = sign * (v0_[k] + a0_[k] * h + j_[k] * h * h / 2);
  st.a = sign * (a0_[k] + j_[k] * h);
  st.jerk = sign * j_[k];
  return st;
}

}  // namespace elevsim
