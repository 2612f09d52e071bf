#pragma once
// The steps of EngineModel::load: the structure elevsim expects of a car model
// (models/car.xml), one function per part of the car, each failing with an
// InputError that names the file and the element, and the load case.

#include <mujoco/mujoco.h>

#include <cmath>
#include <string>

#include "common/input_error.h"
#include "controllers/model/car_parameters.h"
#include "plugin/engine_model.h"

namespace elevsim {

// the compiled model and its file's name, with lookups that fail naming the element
struct ModelChecker {
  const mjModel* m;
  std::string source;

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source + ": " + what + " (elevsim expects the structure of models/car.xml)");
  }
  // what names options fields as {field} (common/input_error.h)
  [[noreturn]] void fail_fields(const std::string& what) const {
    throw InputError::about_fields(InputError::literal(source) + ": " + what +
                                   " (elevsim expects the structure of models/car.xml)");
  }
  int id(mjtObj type, const std::string& name, const char* kind) const {
    const int i = mj_name2id(m, type, name.c_str());
    if (i < 0) fail(std::string("no ") + kind + " named '" + name + "'");
    return i;
  }
  int joint_qpos(const std::string& name, int type, const double* axis) const {
    const int j = id(mjOBJ_JOINT, name, "joint");
    if (m->jnt_type[j] != type) fail("joint '" + name + "' has the wrong type");
    const double* a = m->jnt_axis + 3 * j;
    if (std::abs(a[0] - axis[0]) > 1e-9 || std::abs(a[1] - axis[1]) > 1e-9 || std::abs(a[2] - axis[2]) > 1e-9)
      fail("joint '" + name + "' must have axis " + std::to_string(axis[0]) + " " + std::to_string(axis[1]) + " " +
           std::to_string(axis[2]));
    return m->jnt_qposadr[j];
  }
  int sensor(const std::string& name, int type) const {
    const int s = id(mjOBJ_SENSOR, name, "sensor");
    if (m->sensor_type[s] != type) fail("sensor '" + name + "' has the wrong type");
    return m->sensor_adr[s];
  }
};

// the car's six degrees of freedom, joints without springs of their own, an
// explicit integrator
void check_joints_and_integrator(const ModelChecker& L);
// the named body, joints, actuators and sensors (gap_rest and gap_sign come
// with the springs and the guide actuators)
void find_indices(const ModelChecker& L, EngineIndices& x);
// the load case (LoadCase::validate()d): the car's mass and inertia changed in the compiled model
void apply_load_case(const ModelChecker& L, mjModel* m, int car, const LoadCase& load);
// shoe i's spring, on the model after mj_forward: its mount's height h_i and
// rest length; returns d(length)/d(x_c), +1 or -1
double check_spring(const ModelChecker& L, const mjData* d, int i, EngineIndices& x, CarParameters& p);
// shoe i's rail servos rail_x (kp = k2) and rail_v (kv = c2)
void check_rail_servos(const ModelChecker& L, int i, const EngineIndices& x);
// shoe i's guide actuator (its gap_sign from sign_dx, the spring's d(length)/d(x_c))
void check_guide_actuator(const ModelChecker& L, int i, double sign_dx, EngineIndices& x);

}  // namespace elevsim
