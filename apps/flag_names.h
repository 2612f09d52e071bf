#pragma once
// The one place that knows which flag sets which options field: the libraries'
// messages name fields ({noise_scale}, common/input_error.h), the user reads flags.

#include <string>

#include "common/input_error.h"

namespace elevsim {

// the flag of an options field ("noise_scale" -> "--noise-scale"); empty when none sets it
std::string flag_of_field(const std::string& field);
// the message the user reads: each {field} of the error as its flag (a field
// without a flag as its name); a plain message as it is
std::string user_message(const InputError& e);

}  // namespace elevsim
