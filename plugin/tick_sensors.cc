#include "plugin/tick_sensors.h"

namespace elevsim {

namespace {

// mat' vec for a body's n dofs (mat: n x 6), as mj_rnePostConstraint takes it:
// mju_scl for one dof, else mju_mulMatTVec (from zero, adding the rows of
// non-zero entries in order), written out to spare the calls
inline void dofs_times(mjtNum res[6], const mjtNum* mat, const mjtNum* vec, int n) {
  if (n == 1) {
    for (int k = 0; k < 6; ++k) res[k] = mat[k] * vec[0];
    return;
  }
  for (int k = 0; k < 6; ++k) res[k] = 0;
  for (int j = 0; j < n; ++j)
    if (vec[j] != 0)
      for (int k = 0; k < 6; ++k) res[k] += mat[6 * j + k] * vec[j];
}

// a site's angular and linear velocity in the site's frame, as
// mj_objectVelocity gives it (flg_local): its body's cvel moved to the site and
// turned into the site's frame
void site_velocity(const mjModel* m, const mjData* d, int site, mjtNum res[6]) {
  const int b = m->site_bodyid[site];
  mju_transformSpatial(res, d->cvel + 6 * b, 0, d->site_xpos + 3 * site, d->subtree_com + 3 * m->body_rootid[b],
                       d->site_xmat + 9 * site);
}

// a site's angular and linear acceleration in the site's frame, as
// mj_objectAcceleration gives it (flg_local): its body's cacc moved to the site
// and turned into the site's frame, the linear part plus vel_rot x vel_lin,
// vel the site's velocity (site_velocity)
void site_acceleration(const mjModel* m, const mjData* d, int site, const mjtNum vel[6], mjtNum res[6]) {
  const int b = m->site_bodyid[site];
  mju_transformSpatial(res, d->cacc + 6 * b, 0, d->site_xpos + 3 * site, d->subtree_com + 3 * m->body_rootid[b],
                       d->site_xmat + 9 * site);
  mjtNum correction[3];
  mju_cross(correction, vel, vel + 3);
  mju_addTo3(res + 3, correction);
}

}  // namespace

TickSensors::TickSensors(const mjModel* m, const EngineIndices& x) {
  warmstart_.resize(static_cast<size_t>(m->nv));
  std::vector<int> adrs = {x.s_tilt, x.s_tilt_rate, x.s_acc_com, x.s_acc_floor};
  adrs.insert(adrs.end(), x.s_gap.begin(), x.s_gap.end());
  adrs.insert(adrs.end(), x.s_force.begin(), x.s_force.end());
  std::vector<char> needed(static_cast<size_t>(m->nbody), 0);
  for (int adr : adrs) {
    int s = 0;
    while (s < m->nsensor && m->sensor_adr[s] != adr) ++s;
    if (s == m->nsensor || m->sensor_cutoff[s] > 0) {
      direct_ = false;
      return;
    }
    const Sensor sensor{m->sensor_type[s], m->sensor_objid[s], adr};
    switch (sensor.type) {
      case mjSENS_JOINTPOS:
      case mjSENS_TENDONPOS: pos_vel_.push_back(sensor); break;
      case mjSENS_GYRO:
        if (m->sensor_objtype[s] != mjOBJ_SITE) direct_ = false;
        pos_vel_.push_back(sensor);
        break;
      case mjSENS_ACTUATORFRC: acc_.push_back(sensor); break;
      case mjSENS_ACCELEROMETER:
        if (m->sensor_objtype[s] != mjOBJ_SITE) direct_ = false;
        for (int b = m->site_bodyid[sensor.objid]; b > 0; b = m->body_parentid[b]) needed[b] = 1;
        acc_.push_back(sensor);
        break;
      default: direct_ = false;
    }
  }
  // bodies are numbered after their parents: ascending order computes a parent first
  for (int b = 1; b < m->nbody; ++b)
    if (needed[b]) bodies_.push_back(b);
}

void TickSensors::sample_by_stages(const mjModel* m, mjData* d) {
  mj_sensorPos(m, d);
  mj_sensorVel(m, d);
  mj_fwdActuation(m, d);
  mj_fwdAcceleration(m, d);
  mj_fwdConstraint(m, d);
  mj_sensorAcc(m, d);
}

// cacc of the accelerometers' bodies: mj_rnePostConstraint's forward pass,
// cacc = cacc_parent + cdof_dot qvel + cdof qacc from the world's -gravity,
// without the bodies' forces (cfrc_int, cfrc_ext) that no measured sensor reads
void TickSensors::body_accelerations(const mjModel* m, mjData* d) const {
  for (int k = 0; k < 3; ++k) {
    d->cacc[k] = 0;
    d->cacc[3 + k] = -1 * m->opt.gravity[k];
  }
  mjtNum term[6];
  for (int b : bodies_) {
    const int adr = m->body_dofadr[b], n = m->body_dofnum[b];
    mjtNum* acc = d->cacc + 6 * b;
    const mjtNum* parent = d->cacc + 6 * m->body_parentid[b];
    dofs_times(term, d->cdof_dot + 6 * adr, d->qvel + adr, n);
    for (int k = 0; k < 6; ++k) acc[k] = term[k] + parent[k];
    dofs_times(term, d->cdof + 6 * adr, d->qacc + adr, n);
    for (int k = 0; k < 6; ++k) acc[k] += term[k];
  }
}

void TickSensors::sample(const mjModel* m, mjData* d) {
  // the constraint solver starts from, and leaves its result in, the warm start
  mju_copy(warmstart_.data(), d->qacc_warmstart, m->nv);
  if (!direct_ || (m->opt.disableflags & mjDSBL_SENSOR)) {
    sample_by_stages(m, d);
  } else {
    // the velocity of the gyro's site, kept for an accelerometer on the same site
    mjtNum vel[6], acc[6];
    int vel_site = -1;
    for (const Sensor& s : pos_vel_) {
      mjtNum* out = d->sensordata + s.adr;
      if (s.type == mjSENS_JOINTPOS) {
        out[0] = d->qpos[m->jnt_qposadr[s.objid]];
      } else if (s.type == mjSENS_TENDONPOS) {
        out[0] = d->ten_length[s.objid];
      } else {  // gyro: the site's angular velocity in the site's frame
        site_velocity(m, d, s.objid, vel);
        vel_site = s.objid;
        mju_copy3(out, vel);
      }
    }
    mj_fwdActuation(m, d);
    mj_fwdAcceleration(m, d);
    // no constraint rows (this car has no contacts, no equalities): the
    // solver's result is the unconstrained acceleration
    if (d->nefc == 0)
      mju_copy(d->qacc, d->qacc_smooth, m->nv);
    else
      mj_fwdConstraint(m, d);
    if (!bodies_.empty()) body_accelerations(m, d);
    for (const Sensor& s : acc_) {
      mjtNum* out = d->sensordata + s.adr;
      if (s.type == mjSENS_ACTUATORFRC) {
        out[0] = d->actuator_force[s.objid];
      } else {  // accelerometer: the site's linear acceleration in the site's frame
        if (s.objid != vel_site) {
          site_velocity(m, d, s.objid, vel);
          vel_site = s.objid;
        }
        site_acceleration(m, d, s.objid, vel, acc);
        mju_copy3(out, acc + 3);
      }
    }
  }
  mju_copy(d->qacc_warmstart, warmstart_.data(), m->nv);
}

}  // namespace elevsim
