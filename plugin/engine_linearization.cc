#include "plugin/engine_linearization.h"

namespace elevsim {

EngineLinearization linearize_engine(const EngineModel& engine, double eps) {
  ModelPtr m(mj_copyModel(nullptr, engine.model()));
  std::string method = "mjd_transitionFD (centred, eps " + std::to_string(eps) + ")";
  if (m->opt.integrator == mjINT_RK4) {
    m->opt.integrator = mjINT_EULER;
    // Euler's error is first order in its step: 1/40 of the model's 1 ms, 25 us,
    // leaves 0.05 % on the roller modes
    m->opt.timestep /= 40;
    method += " on the model switched to Euler at timestep/40";
  }
  method += ", eigenvalues z mapped by s = ln(z)/dt";
  DataPtr d(mj_makeData(m.get()));  // not bound to a controller: ctrl stays 0
  mj_forward(m.get(), d.get());
  const int nx = 2 * m->nv + m->na;
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMajor A(nx, nx), B(nx, m->nu);
  mjd_transitionFD(m.get(), d.get(), eps, 1, A.data(), B.data(), nullptr, nullptr);
  return {A, B, m->opt.timestep, method};
}

Eigen::MatrixXd step_jacobian_fd(const EngineModel& engine, double eps) {
  const mjModel* m = engine.model();
  DataPtr d = engine.make_data();
  const int nv = m->nv;
  Eigen::MatrixXd A(2 * nv, 2 * nv);
  Eigen::VectorXd plus(2 * nv), minus(2 * nv);
  for (int j = 0; j < 2 * nv; ++j) {
    for (int sign : {1, -1}) {
      mj_resetData(m, d.get());
      if (j < nv)
        d->qpos[j] += sign * eps;  // slide and hinge joints: qpos is the tangent space
      else
        d->qvel[j - nv] += sign * eps;
      mj_step(m, d.get());
      Eigen::VectorXd& x = sign > 0 ? plus : minus;
      for (int i = 0; i < nv; ++i) {
        x(i) = d->qpos[i];
        x(nv + i) = d->qvel[i];
      }
    }
    A.col(j) = (plus - minus) / (2 * eps);
  }
  return A;
}

}  // namespace elevsim
