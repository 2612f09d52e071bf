#pragma once
// The compiled MuJoCo car model: loading (built-in models/car.xml or a user's
// MJCF of the same structure), validation, the load case, and the indices of
// the named joints, actuators and sensors. The analytic model's parameters are
// read back from here (one source of numbers).

#include <mujoco/mujoco.h>

#include <array>
#include <functional>
#include <memory>
#include <string>

#include "controllers/model/car_parameters.h"

namespace elevsim {

const char* embedded_car_xml();  // models/car.xml, compiled in

// a guide-shoe actuator's rating that --force-limit may give (N): the one range
// of the flag's check and of LoadCase::validate
inline constexpr double kMinForceLimit_n = 1, kMaxForceLimit_n = 1e6;

struct LoadCase {
  std::string load = "light";  // "light" (Table 2) or "heavy" (+ rated load)
  double mass_kg = 0;          // > 0 overrides the car mass m_c
  double inertia_kgm2 = 0;     // > 0 overrides the tilt inertia I_c
  double force_limit_n = 0;    // > 0 overrides the guide actuators' force limit (N, each)

  // throws an InputError naming the field and its unit ({mass_kg} must be positive (kg))
  void validate() const;
};

// addresses in mjModel/mjData of everything elevsim reads or drives
struct EngineIndices {
  int car_body = -1;
  int qpos_x = -1, qpos_tilt = -1;  // car_x, car_tilt
  std::array<int, 4> qpos_shoe{};   // shoe<i>_x
  std::array<int, 4> act_rail_x{}, act_rail_v{}, act_guide{};
  // sensordata addresses (first component)
  int s_acc_com = -1, s_acc_floor = -1, s_linacc_com = -1, s_linacc_floor = -1;
  int s_car_x = -1, s_car_v = -1, s_tilt = -1, s_tilt_rate = -1, s_tilt_acc = -1;
  std::array<int, 4> s_roller_x{}, s_gap{}, s_force{};
  std::array<double, 4> gap_rest{};  // spring lengths at rest (m)
  // gap_i = gap_sign_i (length_i - rest_i) = x_i - (x_c + h_i theta): the roller's
  // displacement relative to the car at its mount, + towards +x, on both rails
  std::array<double, 4> gap_sign{};
};

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using DataPtr = std::unique_ptr<mjData, MjDataDeleter>;

class EngineModel {
 public:
  // mjcf_file empty: the built-in car. Throws InputError naming the file.
  static EngineModel load(const std::string& mjcf_file, const LoadCase& load = {});

  const mjModel* model() const { return m_.get(); }
  const EngineIndices& idx() const { return idx_; }
  const CarParameters& parameters() const { return p_; }
  const std::string& source() const { return source_; }
  const std::string& load_name() const { return load_; }
  double timestep() const { return m_->opt.timestep; }
  DataPtr make_data() const;
  // A copy on a model of its own with `edit` applied to the model's numbers
  // (masses, stiffnesses, gains; never its structure), mj_setConst called and
  // the analytic parameters read back from the edited model.
  EngineModel edited(const std::function<void(mjModel*)>& edit) const;

 private:
  ModelPtr m_;
  EngineIndices idx_;
  CarParameters p_;
  std::string source_, load_;
};

}  // namespace elevsim
