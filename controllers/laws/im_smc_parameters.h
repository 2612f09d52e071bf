#pragma once
// The IM-SMC law's parameters that a user (--smc KEY=VALUE,...) or a tuner may
// set: one table of {key, unit, meaning, range, member}. The parser, the
// range checks, the help text and ImSmcOptions' own validation all read it.

#include <functional>
#include <string>
#include <vector>

#include "controllers/laws/im_smc_controller.h"

namespace elevsim {

struct ImSmcParameter {
  std::string key;      // as --smc takes it
  std::string unit;     // SI unit; empty for a pure number or a 0/1 switch
  std::string meaning;  // a few words, with the paper's symbol
  double lo, hi;        // allowed range [lo, hi] (lo excluded when lo_open)
  bool lo_open = false;
  bool whole = false;  // a whole number (a count, or a 0/1 switch)
  std::function<void(ImSmcOptions&, double)> set;
  std::function<double(const ImSmcOptions&)> get;

  // empty when v is allowed, else what is allowed ("must be positive (m/s)")
  std::string check(double v) const;
};

const std::vector<ImSmcParameter>& im_smc_parameters();
// throws std::invalid_argument for an unknown key
const ImSmcParameter& im_smc_parameter(const std::string& key);
// "lambda_x (1/s, > 0), ...": the keys with their units and ranges, for help texts
std::string im_smc_parameter_help();
// throws std::invalid_argument naming the first parameter of o out of its range
void validate_im_smc_options(const ImSmcOptions& o);

}  // namespace elevsim
