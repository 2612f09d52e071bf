#include "controllers/laws/im_smc_parameters.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "common/number_text.h"

namespace elevsim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string range_text(const ImSmcParameter& p) {
  std::string r;
  if (p.whole && p.lo == 0 && p.hi == 1 && p.unit.empty())
    r = "0 or 1";
  else if (p.whole && std::isfinite(p.hi))
    r = "a whole number in " + number_text(p.lo) + ".." + number_text(p.hi);
  else if (p.lo == 0 && std::isinf(p.hi))
    r = p.lo_open ? "positive" : "zero or positive";
  else
    r = "in " + std::string(p.lo_open ? "(" : "[") + number_text(p.lo) + ", " + number_text(p.hi) + "]";
  return p.unit.empty() ? r : r + " (" + p.unit + ")";
}

// a real member of ImSmcOptions
ImSmcParameter real(std::string key, std::string unit, std::string meaning, double lo, double hi, bool lo_open,
                    double ImSmcOptions::*m) {
  return {std::move(key),
          std::move(unit),
          std::move(meaning),
          lo,
          hi,
          lo_open,
          false,
          [m](ImSmcOptions& o, double v) { o.*m = v; },
          [m](const ImSmcOptions& o) { return o.*m; }};
}

ImSmcParameter flag(std::string key, std::string meaning, bool ImSmcOptions::*m) {
  return {std::move(key),
          "",
          std::move(meaning),
          0,
          1,
          false,
          true,
          [m](ImSmcOptions& o, double v) { o.*m = v != 0; },
          [m](const ImSmcOptions& o) { return o.*m ? 1.0 : 0.0; }};
}

std::vector<ImSmcParameter> make_table() {
  std::vector<ImSmcParameter> t = {
      real("lambda_x", "1/s", "sliding-surface slope of translation, lambda in Eq. 17", 0, kInf, false,
           &ImSmcOptions::lambda_x),
      real("lambda_theta", "1/s", "sliding-surface slope of tilt, Eq. 18", 0, kInf, false, &ImSmcOptions::lambda_theta),
      real("q", "1/s", "linear reaching rate (not in the paper's Eq. 19)", 0, kInf, false, &ImSmcOptions::q),
      real("eta", "m/s^2", "switching gain eta of Eq. 19", 0, kInf, false, &ImSmcOptions::eta),
      real("delta", "m/s", "boundary layer delta of Eq. 19", 0, kInf, true, &ImSmcOptions::delta),
      {"horizon", "steps", "prediction steps N of the equivalent control", 1, 100, false, true,
       [](ImSmcOptions& o, double v) { o.horizon = static_cast<int>(v); },
       [](const ImSmcOptions& o) { return static_cast<double>(o.horizon); }},
      real("mu", "", "weight on the virtual input, relative to the prediction's gain", 0, kInf, false,
           &ImSmcOptions::mu),
      flag("law_with_lag", "predict with the actuator lag in the law's model", &ImSmcOptions::law_with_lag),
      flag("rate_gyro", "the observer also reads the tilt rate gyro", &ImSmcOptions::rate_gyro),
      flag("block_mean_outputs", "the model's outputs are block means", &ImSmcOptions::block_mean_outputs),
      real("rho_m", "m", "length that scales the tilt row", 0, kInf, true, &ImSmcOptions::rho_m),
      real("adapt_memory_s", "s", "adapt on: the estimator's memory", 0, kInf, true, &ImSmcOptions::adapt_memory_s),
      real("adapt_warmup_s", "s", "adapt on: estimates used from this time on", 0, kInf, false,
           &ImSmcOptions::adapt_warmup_s),
      real("adapt_update_s", "s", "adapt on: the law re-interpolated this often", 0, kInf, true,
           &ImSmcOptions::adapt_update_s),
      {"adapt_window", "ticks", "adapt on: window W of the estimator's integral form", 1, 127, false, true,
       [](ImSmcOptions& o, double v) { o.estimator.window = static_cast<int>(v); },
       [](const ImSmcOptions& o) { return static_cast<double>(o.estimator.window); }},
      {"adapt_passes", "", "adapt on: further moving averages of the estimator", 0, 3, false, true,
       [](ImSmcOptions& o, double v) { o.estimator.passes = static_cast<int>(v); },
       [](const ImSmcOptions& o) { return static_cast<double>(o.estimator.passes); }},
      real("adaptive_memory_s", "s", "im-smc-adaptive: the online identification's memory", 0, kInf, true,
           &ImSmcOptions::adaptive_memory_s),
      real("adaptive_min_excitation", "m/s^2",
           "im-smc-adaptive: a window less excited (the net force over the model car's mass, RMS; the moment "
           "likewise in rad/s^2) moves nothing",
           0, kInf, false, &ImSmcOptions::adaptive_min_excitation),
      real("adaptive_max_step", "", "im-smc-adaptive: the design load's largest relative step per update", 0, 1, true,
           &ImSmcOptions::adaptive_max_step),
      real("adaptive_fallback_s", "s", "im-smc-adaptive: not excited this long, back toward the commissioned model", 0,
           kInf, true, &ImSmcOptions::adaptive_fallback_s),
      flag("adaptive_lifted", "im-smc-adaptive: identify the whole lifted model (Eq. 11) instead of the body's rows",
           &ImSmcOptions::adaptive_lifted),
      real("map_feedforward", "", "im-smc-map: the part of the mapped rail's effect the law cancels", 0, 1, false,
           &ImSmcOptions::map_feedforward),
  };
  return t;
}

}  // namespace

std::string ImSmcParameter::check(double v) const {
  const bool in = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi && (!whole || v == std::floor(v));
  return in ? std::string() : "must be " + range_text(*this);
}

const std::vector<ImSmcParameter>& im_smc_parameters() {
  static const std::vector<ImSmcParameter> t = make_table();
  return t;
}

const ImSmcParameter& im_smc_parameter(const std::string& key) {
  for (const auto& p : im_smc_parameters())
    if (p.key == key) return p;
  std::string keys;
  for (const auto& p : im_smc_parameters()) keys += (keys.empty() ? "" : ", ") + p.key;
  throw std::invalid_argument("unknown key '" + key + "' (" + keys + ")");
}

std::string im_smc_parameter_help() {
  std::string h;
  for (const auto& p : im_smc_parameters()) h += (h.empty() ? "" : ", ") + p.key + " (" + range_text(p) + ")";
  return h;
}

void validate_im_smc_options(const ImSmcOptions& o) {
  for (const auto& p : im_smc_parameters())
    if (const std::string e = p.check(p.get(o)); !e.empty())
      throw std::invalid_argument("IM-SMC " + p.key + " is " + number_text(p.get(o)) + ": " + e);
}

}  // namespace elevsim
