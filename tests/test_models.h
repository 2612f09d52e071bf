#pragma once
// Variants of the built-in car model for tests: models/car.xml with one piece
// of text replaced, written to a temporary file.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "plugin/engine_model.h"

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

}  // namespace elevsim::test
