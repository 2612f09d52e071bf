#include "plugin/engine_model.h"

#include <cmath>
#include <cstring>
#include <filesystem>

#include "analysis/input_error.h"

namespace elevsim {

namespace {

struct Loader {
  const mjModel* m;
  std::string source;

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source + ": " + what + " (elevsim expects the structure of models/car.xml)");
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

ModelPtr compile(const std::string& file, std::string& source) {
  char err[1024] = "";
  mjModel* m = nullptr;
  if (file.empty()) {
    source = "built-in models/car.xml";
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    const char* xml = embedded_car_xml();
    const int size = static_cast<int>(std::strlen(xml));
    if (mj_makeEmptyFileVFS(vfs.get(), "car.xml", size) != 0) throw std::runtime_error("cannot create MuJoCo VFS");
    const int i = mj_findFileVFS(vfs.get(), "car.xml");
    std::memcpy(vfs->filedata[i], xml, size);
    m = mj_loadXML("car.xml", vfs.get(), err, sizeof err);
    mj_deleteVFS(vfs.get());
  } else {
    source = file;
    if (!std::filesystem::is_regular_file(file)) throw InputError("--mjcf " + file + ": no such file");
    m = mj_loadXML(file.c_str(), nullptr, err, sizeof err);
  }
  if (!m) {
    std::string e = err;
    while (!e.empty() && (e.back() == '\n' || e.back() == ' ')) e.pop_back();
    for (auto& c : e)
      if (c == '\n') c = ' ';
    throw InputError(source + ": MuJoCo cannot load the model: " + e);
  }
  return ModelPtr(m);
}

// the analytic model's parameters that are numbers of the compiled model (not
// its geometry): masses, inertia, springs, rail contact, force limits
void read_dynamics(const mjModel* m, const EngineIndices& x, CarParameters& p) {
  p.m_c = m->body_mass[x.car_body];
  p.I_c = m->body_inertia[3 * x.car_body + 1];
  for (int i = 0; i < 4; ++i) {
    const int spring = m->actuator_trnid[2 * x.act_guide[i]];
    const int shoe_body = m->jnt_bodyid[m->actuator_trnid[2 * x.act_rail_x[i]]];
    p.m_r[i] = m->body_subtreemass[shoe_body];
    p.k1[i] = m->tendon_stiffness[spring];
    p.c1[i] = m->tendon_damping[spring];
    p.k2[i] = m->actuator_gainprm[mjNGAIN * x.act_rail_x[i]];
    p.c2[i] = m->actuator_gainprm[mjNGAIN * x.act_rail_v[i]];
    p.u_max[i] = m->actuator_forcerange[2 * x.act_guide[i] + 1];
  }
}

}  // namespace

EngineModel EngineModel::edited(const std::function<void(mjModel*)>& edit) const {
  EngineModel e;
  e.m_.reset(mj_copyModel(nullptr, m_.get()));
  if (!e.m_) throw std::runtime_error("mj_copyModel failed");
  e.idx_ = idx_;
  e.p_ = p_;
  e.source_ = source_;
  e.load_ = load_;
  edit(e.m_.get());
  DataPtr d = e.make_data();
  mj_setConst(e.m_.get(), d.get());  // derived quantities after the edit
  read_dynamics(e.m_.get(), e.idx_, e.p_);
  try {
    e.p_.validate();
  } catch (const InvalidParameter& err) {
    throw InputError(e.source_ + " (edited): " + err.what());
  }
  return e;
}

DataPtr EngineModel::make_data() const {
  DataPtr d(mj_makeData(m_.get()));
  if (!d) throw std::runtime_error("mj_makeData failed");
  return d;
}

EngineModel EngineModel::load(const std::string& mjcf_file, const LoadCase& load) {
  EngineModel e;
  e.m_ = compile(mjcf_file, e.source_);
  mjModel* m = e.m_.get();
  const Loader L{m, e.source_};
  if (m->nv != 6) L.fail("the car has " + std::to_string(m->nv) + " degrees of freedom, not 6");
  for (int j = 0; j < m->njnt; ++j) {
    const int dof = m->jnt_dofadr[j];
    const std::string n = mj_id2name(m, mjOBJ_JOINT, j) ? mj_id2name(m, mjOBJ_JOINT, j) : std::to_string(j);
    if (m->dof_armature[dof] != 0 || m->dof_damping[dof] != 0 || m->jnt_stiffness[j] != 0 ||
        m->dof_frictionloss[dof] != 0 || m->jnt_limited[j])
      L.fail("joint '" + n + "' must have no armature, damping, stiffness, friction loss or limits: the springs "
             "and dampers of the car are its tendons and rail actuators");
    const double* jp = m->jnt_pos + 3 * j;
    if (std::abs(jp[0]) + std::abs(jp[1]) + std::abs(jp[2]) > 1e-12)
      L.fail("joint '" + n + "' must sit at its body's origin (the car's joints at its centre of mass)");
  }
  if (m->opt.integrator != mjINT_RK4 && m->opt.integrator != mjINT_EULER)
    L.fail("use integrator RK4 (or Euler); the implicit integrator damps the car modes numerically");

  EngineIndices& x = e.idx_;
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

  // load case: change the car's mass and inertia in the compiled model
  const int car = x.car_body;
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
    if (num < 0) L.fail("--load heavy needs <numeric name=\"rated_load_mass\"> (or give --mass)");
    mass = m0 + m->numeric_data[m->numeric_adr[num]];
    inertia = I0 * mass / m0;  // the load keeps the car's radius of gyration
  } else if (load.load != "light") {
    throw InputError("--load " + load.load + ": use light or heavy");
  }
  if (load.mass_kg != 0) {
    if (!(load.mass_kg > 0)) throw InputError("--mass must be positive (kg)");
    if (load.inertia_kgm2 == 0) inertia = I0 * load.mass_kg / m0;
    mass = load.mass_kg;
  }
  if (load.inertia_kgm2 != 0) {
    if (!(load.inertia_kgm2 > 0)) throw InputError("--inertia must be positive (kg m^2)");
    inertia = load.inertia_kgm2;
  }
  e.load_ = load.load;
  m->body_mass[car] = mass;
  for (int k = 0; k < 3; ++k) m->body_inertia[3 * car + k] *= inertia / I0;

  DataPtr d = e.make_data();
  mj_setConst(m, d.get());  // derived quantities after the mass change
  mj_forward(m, d.get());

  // parameters of the analytic model, read back from the compiled model
  CarParameters& p = e.p_;
  const double* com = d->xipos + 3 * car;
  p.floor_height = d->site_xpos[3 * L.id(mjOBJ_SITE, "car_floor", "site") + 2] - com[2];
  for (int i = 0; i < 4; ++i) {
    const std::string n = std::to_string(i + 1);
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

    const int rx = x.act_rail_x[i], rv = x.act_rail_v[i], g = x.act_guide[i];
    const double* gx = m->actuator_gainprm + mjNGAIN * rx;
    const double* bx = m->actuator_biasprm + mjNBIAS * rx;
    const double* gv = m->actuator_gainprm + mjNGAIN * rv;
    const double* bv = m->actuator_biasprm + mjNBIAS * rv;
    if (m->actuator_trntype[rx] != mjTRN_JOINT || m->actuator_trnid[2 * rx] != mj_name2id(m, mjOBJ_JOINT, ("shoe" + n + "_x").c_str()) ||
        gx[0] <= 0 || bx[1] != -gx[0] || m->actuator_ctrllimited[rx])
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

    // guide actuator: a motor on spring i whose + force pushes the car towards +x
    const double sign_dx = a[0] > b[0] ? 1.0 : -1.0;  // d(length)/d(x_c)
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
    if (load.force_limit_n != 0) {  // --force-limit: the actuators' rating, for this run
      if (!(load.force_limit_n > 0)) throw InputError("--force-limit must be positive (N)");
      m->actuator_forcerange[2 * g] = -load.force_limit_n;
      m->actuator_forcerange[2 * g + 1] = load.force_limit_n;
      if (m->actuator_ctrllimited[g]) {
        m->actuator_ctrlrange[2 * g] = -load.force_limit_n;
        m->actuator_ctrlrange[2 * g + 1] = load.force_limit_n;
      }
    }
  }
  read_dynamics(m, x, p);
  try {
    p.validate();
  } catch (const InvalidParameter& err) {
    throw InputError(e.source_ + ": " + err.what());
  }
  return e;
}

}  // namespace elevsim
