#pragma once
// The options of ControlOptions that a flag sets, one row each: the field (the
// name messages use, {delay_s}), the flag, the help, and what the field allows:
// a number's range in its unit, or a typed choice's names. The one source of
// these defaults' words, ranges and names: the flags (apps/common_options),
// ControlOptions::validate, a sweep file's checks (cases/sweep/sweep_spec) and
// the field-to-flag table (apps/flag_names) all read the rows.

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "cases/case_options.h"

namespace elevsim {

struct ControlOptionRow {
  enum class Group { Sensors, Design };  // where the flag sits in the help: the host's sensors, or the design
  std::string field, flag, help;
  Group group = Group::Sensors;

  // a number: its field, the allowed range [lo, hi] (above lo when above_lo),
  // and the unit as printed ("s", "Hz"; or what the number is)
  double ControlOptions::*number = nullptr;
  double lo = 0, hi = std::numeric_limits<double>::infinity();
  bool above_lo = false;
  std::string unit;

  // a choice: its names, and how the field names its value and takes one by name
  std::vector<std::string> choices;
  std::function<std::string(const ControlOptions&)> chosen;
  std::function<void(ControlOptions&, const std::string&)> choose;

  // a name whose own table says which it allows (the sensor set, the
  // experiment): the field, the check's word in the help ("SET"), and the
  // check, which throws the table's InputError for a name it has not
  std::string ControlOptions::*text = nullptr;
  std::string check_word;
  std::function<void(const std::string&)> check_text;

  // "within 0..1 (s)", "positive (Hz)", "within 0..1000, above 0 (a factor of the sensor densities)"
  std::string range_text() const;
  // "" when v is allowed, else "must be " + range_text()
  std::string refusal(double v) const;
  // "" when the name is one of the choices, else "use " + choice_list()
  std::string refusal(const std::string& name) const;
  std::string choice_list() const;  // "a, b or c"
  // the field's value as the flag would name it (a number as printed)
  std::string value_text(const ControlOptions& o) const;
};

const std::vector<ControlOptionRow>& control_option_rows();
// the row of `field`; throws std::out_of_range for a field with none
const ControlOptionRow& control_option_row(const std::string& field);

}  // namespace elevsim
