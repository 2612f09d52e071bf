#pragma once
// A JSON file read whole: the tuned parts' files (controllers/tuning/tuned_part.h) and
// the identified model (cases/controller_files) are read through it.

#include <nlohmann/json.hpp>
#include <string>

namespace elevsim {

// the file's JSON; an InputError naming the file when it cannot be opened or
// is not JSON (a number beyond double included)
nlohmann::json read_json_file(const std::string& file);

}  // namespace elevsim
