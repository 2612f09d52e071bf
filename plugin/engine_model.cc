#include "plugin/engine_model.h"

#include <cmath>
#include <cstring>
#include <filesystem>

#include "common/input_error.h"
#include "common/range_text.h"
#include "plugin/engine_model_checks.h"

namespace elevsim {

namespace {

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
    if (!std::filesystem::is_regular_file(file))
      throw InputError::about_fields("{mjcf} " + InputError::literal(file) + ": no such file");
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

namespace {

// LoadCase::force_limit_n (checked by LoadCase::validate): the guide actuator's rating, for this run
void apply_force_limit(mjModel* m, int guide, double force_limit_n) {
  if (force_limit_n == 0) return;
  m->actuator_forcerange[2 * guide] = -force_limit_n;
  m->actuator_forcerange[2 * guide + 1] = force_limit_n;
  if (m->actuator_ctrllimited[guide]) {
    m->actuator_ctrlrange[2 * guide] = -force_limit_n;
    m->actuator_ctrlrange[2 * guide + 1] = force_limit_n;
  }
}

}  // namespace

void LoadCase::validate() const {
  auto fail = [](const std::string& text) { throw InputError::about_fields(text); };
  if (load != "light" && load != "heavy") fail("{load} " + InputError::literal(load) + ": use light or heavy");
  // 0: the model's own value
  if (mass_kg != 0 && !(mass_kg > 0)) fail("{mass_kg} must be positive (kg)");
  if (inertia_kgm2 != 0 && !(inertia_kgm2 > 0)) fail("{inertia_kgm2} must be positive (kg m^2)");
  if (force_limit_n != 0 && !(force_limit_n >= kMinForceLimit_n && force_limit_n <= kMaxForceLimit_n))
    fail("{force_limit_n} must be " + range_text(kMinForceLimit_n, kMaxForceLimit_n, false, "N") +
         ": a guide-shoe actuator's rating");
}

EngineModel EngineModel::load(const std::string& mjcf_file, const LoadCase& load) {
  load.validate();
  EngineModel e;
  e.m_ = compile(mjcf_file, e.source_);
  mjModel* m = e.m_.get();
  const ModelChecker L{m, e.source_};
  check_joints_and_integrator(L);
  find_indices(L, e.idx_);
  apply_load_case(L, m, e.idx_.car_body, load);
  e.load_ = load.load;

  DataPtr d = e.make_data();
  mj_setConst(m, d.get());  // derived quantities after the mass change
  mj_forward(m, d.get());

  // parameters of the analytic model, read back from the compiled model
  CarParameters& p = e.p_;
  p.floor_height = d->site_xpos[3 * L.id(mjOBJ_SITE, "car_floor", "site") + 2] - d->xipos[3 * e.idx_.car_body + 2];
  for (int i = 0; i < 4; ++i) {
    const double sign_dx = check_spring(L, d.get(), i, e.idx_, p);
    check_rail_servos(L, i, e.idx_);
    check_guide_actuator(L, i, sign_dx, e.idx_);
    apply_force_limit(m, e.idx_.act_guide[i], load.force_limit_n);
  }
  read_dynamics(m, e.idx_, p);
  try {
    p.validate();
  } catch (const InvalidParameter& err) {
    throw InputError(e.source_ + ": " + err.what());
  }
  return e;
}

}  // namespace elevsim
