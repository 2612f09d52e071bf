#pragma once
// Variants of the built-in car model for tests: models/car.xml with one piece
// of text replaced, written to a temporary file.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>

#include "plugin/engine_model.h"
#include "plugin/rail_profile.h"

namespace elevsim::test {

inline std::string edited_car_model(const std::string& from, const std::string& to) {
  std::string xml = embedded_car_xml();
  const auto pos = xml.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) xml.replace(pos, from.size(), to);
  const auto path = std::filesystem::temp_directory_path() /
                    ("elevsim_model_" + std::to_string(std::hash<std::string>{}(from + "\n" + to)) + ".xml");
  std::ofstream(path) << xml;
  return path.string();
}

// a rail for the car's shoes: `spec` (default white noise), seeded
inline std::unique_ptr<RailExcitation> rail_for(const EngineModel& e, double duration, uint64_t seed,
                                                const std::string& spec = "white") {
  RailContext c;
  c.duration_s = duration;
  c.h = e.parameters().h;
  c.seed = seed;
  return make_rail(spec, c);
}

}  // namespace elevsim::test
