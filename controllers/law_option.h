#pragma once
// An option a controller kind takes from the command line (--smc, --adapt),
// declared by the kind beside its factory (controllers/kinds/): the commands
// add its flag from here, a run refuses it when no chosen controller takes it,
// and controller_setup (cases/case_options) hands its value to `apply`, which
// sets it in the setup's hand values. The options field is `key`: messages
// name it as {key}, sweep files and results by it.

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "controllers/law_parameters.h"

namespace elevsim {

struct LawOption {
  std::string key;       // the options field, "adapt"
  std::string flag;      // "--adapt"
  std::string help;      // the flag's help: which controllers take it, its grammar and units
  std::string fallback;  // the value when the option is not given: "" or "off"
  // the values it takes ("on", "off"), checked where every option is
  // (ControlOptions::validate); empty: any text `apply` accepts
  std::vector<std::string> choices;
  // with the run's control settings in the results (control_settings_json)
  bool recorded = false;
  // sets the value in the setup's hand values; a bad value is an InputError naming {key}
  std::function<void(const std::string& value, LawParameters& hand)> apply;
  // a value that only some of the kinds declaring the option take (--smc's
  // map_feedforward, for the rail-map kinds): {the value's words, the names
  // of the kinds that take it}; empty words when every kind that declares the
  // option takes the value. Null: every value is for every such kind
  std::function<std::pair<std::string, std::vector<std::string>>(const std::string& value)> narrowed;
};

}  // namespace elevsim
