#include "plugin/engine_model_checks.h"

#include <cmath>

#include "common/input_error.h"

namespace elevsim {

// the car's six degrees of freedom, joints without springs of their own, an
// explicit integrator
void check_joints_and_integrator(const ModelChecker& L) {
  const mjModel* m = L.m;
  if (m->nv != 6) L.fail("the car has " + std::to_string(m->nv) + " degrees of freedom, not 6");
  for (int j = 0; j < m->njnt; ++j) {
    const int dof = m->jnt_dofadr[j];
    const std::string n = mj_id2name(m, mjOBJ_JOINT, j) ? mj_id2name(m, mjOBJ_JOINT, j) : std::to_string(j);
    if (m->dof_armature[dof] != 0 || m->dof_damping[dof] != 0 || m->jnt_stiffness[j] != 0 ||
        m->dof_frictionloss[dof] != 0 || m->jnt_limited[j])
      L.fail("joint '" + n +
             "' must have no armature, damping, stiffness, friction loss or limits: the springs "
             "and dampers of the car are its tendons and rail actuators");
    const double* jp = m->jnt_pos + 3 * j;
    if (std::abs(jp[0]) + std::abs(jp[1]) + std::abs(jp[2]) > 1e-12)
      L.fail("joint '" + n + "' must sit at its body's origin (the car's joints at its centre of mass)");
  }
  if (m->opt.integrator != mjINT_RK4 && m->opt.integrator != mjINT_EULER)
    L.fail("use integrator RK4 (or Euler); the implicit integrator damps the car modes numerically");
}

// the named body, joints, actuators and sensors (gap_rest and gap_sign come
// with the springs and the guide actuators)
void find_indices(const ModelChecker& L, EngineIndices& x) {
  const double ax[3] = {1, 0, 0}, ay[3] = {0, 1, 0};
  x.car_body = L.id(mjOBJ_BODY, "car", "body");
  x.qpos_x = L.joint_qpos("car_x", mjJNT_SLIDE, ax);
  x.qpos_tilt = L.joint_qpos("car_tilt", mjJNT_HINGE, ay);
  for (int i = 0; i < 4; ++i) {
    const std::string n = std::to_string(i + 1);
    x.qpos_shoe[i] = L.joint_qpos("shoe" + n + "_x", mjJNT_SLIDE, ax);
    x.act_rail_x[i] = L.id(mjOBJ_ACTUATOR, "rail_x" + n, "actuator");
    x.act_rail_v[i] = L.id(mjOBJ_ACTUATOR, "rail_v" + n, "actuator");
    x.act_guide[i] = L.id(mjOBJ_ACTUATOR, "guide" + n, "actuator");
    x.s_roller_x[i] = L.sensor("roller_x" + n, mjSENS_JOINTPOS);
    x.s_gap[i] = L.sensor("gap" + n, mjSENS_TENDONPOS);
    x.s_force[i] = L.sensor("force" + n, mjSENS_ACTUATORFRC);
  }
  x.s_acc_com = L.sensor("acc_com", mjSENS_ACCELEROMETER);
  x.s_acc_floor = L.sensor("acc_floor", mjSENS_ACCELEROMETER);
  x.s_linacc_com = L.sensor("linacc_com", mjSENS_FRAMELINACC);
  x.s_linacc_floor = L.sensor("linacc_floor", mjSENS_FRAMELINACC);
  x.s_car_x = L.sensor("car_x", mjSENS_JOINTPOS);
  x.s_car_v = L.sensor("car_v", mjSENS_JOINTVEL);
  x.s_tilt = L.sensor("tilt", mjSENS_JOINTPOS);
  x.s_tilt_rate = L.sensor("tilt_rate", mjSENS_GYRO);
  x.s_tilt_acc = L.sensor("tilt_acc", mjSENS_FRAMEANGACC);
}

// the load case (checked by LoadCase::validate): the car's mass and inertia changed in the compiled model
void apply_load_case(const ModelChecker& L, mjModel* m, int car, const LoadCase& load) {
  const int frame = mj_name2id(m, mjOBJ_BODY, "car_frame");
  if (frame >= 0 && m->body_mass[frame] > 0)
    L.fail("body 'car_frame' must be massless: its mass belongs to the car's <inertial>");
  const double* ipos = m->body_ipos + 3 * car;
  if (std::abs(ipos[0]) + std::abs(ipos[1]) + std::abs(ipos[2]) > 1e-9)
    L.fail("the car's centre of mass must be at the origin of body 'car' (its joints' anchor)");
  const double m0 = m->body_mass[car], I0 = m->body_inertia[3 * car + 1];
  double mass = m0, inertia = I0;
  if (load.load == "heavy") {
    const int num = mj_name2id(m, mjOBJ_NUMERIC, "rated_load_mass");
    if (num < 0) L.fail_fields("{load} heavy needs <numeric name=\"rated_load_mass\"> (or give {mass_kg})");
    mass = m0 + m->numeric_data[m->numeric_adr[num]];
    inertia = I0 * mass / m0;  // the load keeps the car's radius of gyration
  }
  if (load.mass_kg != 0) {
    if (load.inertia_kgm2 == 0) inertia = I0 * load.mass_kg / m0;
    mass = load.mass_kg;
  }
  if (load.inertia_kgm2 != 0) inertia = load.inertia_kgm2;
  m->body_mass[car] = mass;
  for (int k = 0; k < 3; ++k) m->body_inertia[3 * car + k] *= inertia / I0;
}

// shoe i's spring (a tendon along x between the car and the shoe, unstretched at
// rest): its mount's height h_i above the centre of mass and the rest length;
// returns d(length)/d(x_c), +1 or -1
double check_spring(const ModelChecker& L, const mjData* d, int i, EngineIndices& x, CarParameters& p) {
  const mjModel* m = L.m;
  const std::string n = std::to_string(i + 1);
  const double* com = d->xipos + 3 * x.car_body;
  const int spring = L.id(mjOBJ_TENDON, "spring" + n, "tendon");
  if (m->tendon_num[spring] != 2 || m->wrap_type[m->tendon_adr[spring]] != mjWRAP_SITE ||
      m->wrap_type[m->tendon_adr[spring] + 1] != mjWRAP_SITE)
    L.fail("tendon 'spring" + n + "' must be a spatial tendon between two sites");
  const int mount = m->wrap_objid[m->tendon_adr[spring]], pin = m->wrap_objid[m->tendon_adr[spring] + 1];
  const double* a = d->site_xpos + 3 * mount;
  const double* b = d->site_xpos + 3 * pin;
  if (std::abs(a[1] - b[1]) > 1e-9 || std::abs(a[2] - b[2]) > 1e-9 || std::abs(a[0] - b[0]) < 1e-6)
    L.fail("tendon 'spring" + n + "' must run along x (its sites differ only in x at rest)");
  const int shoe_body = m->jnt_bodyid[mj_name2id(m, mjOBJ_JOINT, ("shoe" + n + "_x").c_str())];
  if (m->site_bodyid[pin] != shoe_body) L.fail("tendon 'spring" + n + "' must end on a site of shoe " + n);
  if (m->tendon_lengthspring[spring] != d->ten_length[spring])
    L.fail("tendon 'spring" + n + "' must be unstretched at rest (leave springlength unset)");
  p.h[i] = a[2] - com[2];
  x.gap_rest[i] = d->ten_length[spring];
  return a[0] > b[0] ? 1.0 : -1.0;
}

// shoe i's rail servos: rail_x a <position> servo (kp = k2), rail_v a
// <velocity> servo (kv = c2), both plain and unlimited on the shoe's joint
void check_rail_servos(const ModelChecker& L, int i, const EngineIndices& x) {
  const mjModel* m = L.m;
  const std::string n = std::to_string(i + 1);
  const int rx = x.act_rail_x[i], rv = x.act_rail_v[i];
  const double* gx = m->actuator_gainprm + mjNGAIN * rx;
  const double* bx = m->actuator_biasprm + mjNBIAS * rx;
  const double* gv = m->actuator_gainprm + mjNGAIN * rv;
  const double* bv = m->actuator_biasprm + mjNBIAS * rv;
  if (m->actuator_trntype[rx] != mjTRN_JOINT ||
      m->actuator_trnid[2 * rx] != mj_name2id(m, mjOBJ_JOINT, ("shoe" + n + "_x").c_str()) || gx[0] <= 0 ||
      bx[1] != -gx[0] || m->actuator_ctrllimited[rx])
    L.fail("actuator 'rail_x" + n + "' must be an unlimited <position> servo on joint shoe" + n + "_x (kp = k2)");
  auto plain = [&](int a) {
    return m->actuator_dyntype[a] == mjDYN_NONE && m->actuator_gaintype[a] == mjGAIN_FIXED &&
           m->actuator_gear[6 * a] == 1.0 && !m->actuator_forcelimited[a];
  };
  if (!plain(rx) || bx[0] != 0 || bx[2] != 0)
    L.fail("actuator 'rail_x" + n + "' must be a plain <position> servo (gear 1, no dynamics, no force limit)");
  if (!plain(rv) || bv[0] != 0 || bv[1] != 0 ||
      m->actuator_trnid[2 * rv] != mj_name2id(m, mjOBJ_JOINT, ("shoe" + n + "_x").c_str()))
    L.fail("actuator 'rail_v" + n + "' must be a plain <velocity> servo on joint shoe" + n + "_x");
  if (m->actuator_trntype[rv] != mjTRN_JOINT || gv[0] < 0 || bv[2] != -gv[0] || m->actuator_ctrllimited[rv])
    L.fail("actuator 'rail_v" + n + "' must be an unlimited <velocity> servo on joint shoe" + n + "_x (kv = c2)");
}

// shoe i's guide actuator: a plain motor on spring i whose + force pushes the car
// towards +x, with a symmetric force range (the force limit); sign_dx =
// d(length)/d(x_c) of the spring
void check_guide_actuator(const ModelChecker& L, int i, double sign_dx, EngineIndices& x) {
  const mjModel* m = L.m;
  const std::string n = std::to_string(i + 1);
  const int g = x.act_guide[i];
  const int spring = mj_name2id(m, mjOBJ_TENDON, ("spring" + n).c_str());
  if (m->actuator_trntype[g] != mjTRN_TENDON || m->actuator_trnid[2 * g] != spring ||
      std::abs(m->actuator_gear[6 * g]) != 1.0 || m->actuator_gear[6 * g] * sign_dx != 1.0)
    L.fail("actuator 'guide" + n + "' must be a motor on tendon spring" + n + " with gear " +
           (sign_dx > 0 ? "1" : "-1") + " (so that + pushes the car towards +x)");
  if (m->actuator_dyntype[g] != mjDYN_NONE || m->actuator_gaintype[g] != mjGAIN_FIXED ||
      m->actuator_gainprm[mjNGAIN * g] != 1.0 || m->actuator_biastype[g] != mjBIAS_NONE)
    L.fail("actuator 'guide" + n + "' must be a plain <motor> (no dynamics, gain 1, no bias)");
  x.gap_sign[i] = -sign_dx;  // length grows as the roller moves away from the car
  if (!m->actuator_forcelimited[g] || m->actuator_forcerange[2 * g] != -m->actuator_forcerange[2 * g + 1] ||
      !(m->actuator_forcerange[2 * g + 1] > 0))
    L.fail("actuator 'guide" + n + "' needs a symmetric forcerange (the force limit)");
}

}  // namespace elevsim
