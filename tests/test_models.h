#pragma once
// Variants of the built-in car model for tests: models/car.xml with one piece
// of text replaced, written to a temporary file.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>

#include "analysis/csv_table.h"
#include "plugin/engine_model.h"
#include "plugin/rail_profile.h"
#include "tests/scratch.h"

namespace elevsim::test {

inline std::string edited_car_model(const std::string& from, const std::string& to) {
  std::string xml = embedded_car_xml();
  const auto pos = xml.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) xml.replace(pos, from.size(), to);
  // one file per test process and edit: ctest runs tests side by side
  const auto path =
      elevsim::test::scratch_root() / ("elevsim_model_" + std::to_string(getpid()) + "_" +
                                       std::to_string(std::hash<std::string>{}(from + "\n" + to)) + ".xml");
  std::ofstream(path) << xml;
  return path.string();
}

// models/car.xml at a 0.5 ms timestep: two physics steps per 1 kHz control
// tick, which the host's tests of its hold between ticks, its step counts and
// its sampling at the tick are written for (the model itself steps at 1 ms)
inline std::string half_millisecond_car_model() {
  return edited_car_model("<option timestep=\"0.001\"", "<option timestep=\"0.0005\"");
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

// the mean of f(value) over the rows of column c with from <= t < to
template <class F>
double mean_between(const Table& t, const std::string& c, double from, double to, F f) {
  const auto& tt = t.column("t");
  const auto& v = t.column(c);
  double s = 0;
  long n = 0;
  for (size_t k = 0; k < tt.size(); ++k)
    if (tt[k] >= from && tt[k] < to) s += f(v[k]), ++n;
  return s / n;
}
inline double mean_between(const Table& t, const std::string& c, double from, double to) {
  return mean_between(t, c, from, to, [](double x) { return x; });
}
inline double mean_square_between(const Table& t, const std::string& c, double from, double to) {
  return mean_between(t, c, from, to, [](double x) { return x * x; });
}
inline double rms_between(const Table& t, const std::string& c, double from, double to) {
  return std::sqrt(mean_square_between(t, c, from, to));
}

}  // namespace elevsim::test
