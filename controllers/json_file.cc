#include "controllers/json_file.h"

#include <fstream>

#include "common/input_error.h"

namespace elevsim {

nlohmann::json read_json_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {  // parse_error, out_of_range (a number beyond double)
    throw InputError(file + ": not JSON (" + e.what() + ")");
  }
}

}  // namespace elevsim
