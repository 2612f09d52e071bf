#pragma once
// The sensors a controller tick reads (plugin/controller_host.h), computed on
// the step's own mjData inside the control callback, where MuJoCo has done the
// position and velocity stages but not yet the actuation and acceleration
// stages of the forward pass.
//
// MuJoCo's sensor stages compute every sensor of the model, and its
// acceleration stage (mj_sensorAcc) first runs mj_rnePostConstraint: the
// accelerations of all bodies and the forces between them, for the frame
// accelerations, force and torque sensors the model may hold. A tick reads
// fewer: the tilt angle and the gaps (positions), the gyro, the accelerometers
// and the guide actuators' forces. Each of those is computed here the way
// MuJoCo computes it, from the same data by the same operations, so the values
// are the same to the bit: a joint position, a tendon length, an actuator
// force copied; the gyro and the accelerometers as mj_objectVelocity and
// mj_objectAcceleration give them (a body's velocity and acceleration moved to
// the site), the latter on the accelerations (cacc) of the accelerometers'
// bodies and their ancestors only, built as mj_rnePostConstraint builds them. A model with anything else in those
// sensors (a cutoff, another type) gets MuJoCo's sensor stages whole.
//
// What the sample leaves in d is redone by MuJoCo after the callback (the
// actuation, the accelerations, the acceleration sensors); the constraint
// solver's warm start is restored, so the step's own solve starts where it would
// have.

#include <mujoco/mujoco.h>

#include <vector>

#include "plugin/engine_model.h"

namespace elevsim {

class TickSensors {
 public:
  TickSensors(const mjModel* m, const EngineIndices& x);

  // the measured sensors into d->sensordata, with the forces that d->ctrl gives
  // at d's state: its position and velocity stages must be computed (as they
  // are inside the control callback)
  void sample(const mjModel* m, mjData* d);
  // true: the measured sensors one by one; false: MuJoCo's sensor stages whole
  bool direct() const { return direct_; }

 private:
  void sample_by_stages(const mjModel* m, mjData* d);
  void body_accelerations(const mjModel* m, mjData* d) const;

  struct Sensor {
    int type, objid, adr;  // mjtSensor, its object's id, its first value in sensordata
  };
  std::vector<Sensor> pos_vel_, acc_;  // the measured sensors of each stage
  std::vector<int> bodies_;            // the bodies whose cacc the accelerometers read, each after its parent
  bool direct_ = true;
  std::vector<mjtNum> warmstart_;  // d->qacc_warmstart, kept across the sample (nv)
};

}  // namespace elevsim
