#include "controllers/identification/actuator_model_completion.h"

#include <cmath>
#include <stdexcept>

#include "controllers/estimators/load_correction.h"
#include "controllers/identification/model_resampling.h"
#include "controllers/model/car_state_space.h"
#include "controllers/model/discretization.h"

namespace elevsim {

Eigen::MatrixXd state_impulses(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, int H) {
  Eigen::MatrixXd K(A.rows(), B.cols() * H);
  Eigen::MatrixXd AkB = B;
  for (int k = 0; k < H; ++k) {
    K.middleCols(k * B.cols(), B.cols()) = AkB;
    AkB = A * AkB;
  }
  return K;
}

StateMap fit_state_map(const Eigen::MatrixXd& Ki, const Eigen::MatrixXd& Ka) {
  const Eigen::VectorXd scale = Ka.rowwise().norm().cwiseMax(1e-300);
  const Eigen::MatrixXd Kas = scale.cwiseInverse().asDiagonal() * Ka;
  const Eigen::MatrixXd Ts = Kas.transpose().completeOrthogonalDecomposition().solve(Ki.transpose()).transpose();
  StateMap m;
  m.T = Ts * scale.cwiseInverse().asDiagonal();
  m.residual = Ki - m.T * Ka;
  return m;
}

CompletedModel complete_for_im_smc(const DiscreteStateSpace& id, const std::vector<std::string>& outputs,
                                   const CarParameters& p, const ModelCompletionOptions& opt) {
  const long n = id.A.rows();
  if (id.B.cols() != kForceInputs)
    throw std::invalid_argument("the model to complete must have the four force inputs u1..u4 alone (it has " +
                                std::to_string(id.B.cols()) + ")");
  if (static_cast<long>(outputs.size()) != id.C.rows())
    throw std::invalid_argument("output names (" + std::to_string(outputs.size()) + ") do not match the rows of C (" +
                                std::to_string(id.C.rows()) + ")");
  const int ia = name_index(outputs, "a_com");
  if (ia < 0 || name_index(outputs, "theta") < 0)
    throw std::invalid_argument("completing a model for im-smc needs the outputs a_com and theta");
  if (name_index(outputs, "x_c") >= 0) throw std::invalid_argument("the model already has x_c");
  if (!(id.dt > 0)) throw std::invalid_argument("the model's sample time must be positive");

  // x_c = C_a Ac^-2 x, the double integral of the acceleration (XcFrom::AccelerationIntegral)
  const ContinuousModel cm = to_continuous(id);
  const Eigen::RowVectorXd Ca = cm.C.row(ia);
  // Ac^T w = Ca^T gives w^T = Ca Ac^-1; twice, Ca Ac^-2
  const Eigen::PartialPivLU<Eigen::MatrixXd> lut(cm.Ac.transpose());
  const Eigen::VectorXd w1 = lut.solve(Ca.transpose());
  const Eigen::RowVectorXd Cxc = lut.solve(w1).transpose();

  CompletedModel out;

  // the analytic car: actuator path and the rail path of x_r alone (state shift z' = z - G_v x_r)
  const StateSpace an = make_state_space(p, {Output::CarAcceleration, Output::TiltAcceleration});
  const Eigen::MatrixXd Gx = an.B_rail.leftCols(4), Gv = an.B_rail.rightCols(4);
  const Eigen::MatrixXd Bra = an.A * Gv + Gx;
  const ZohSystem zu = discretize_zoh(an.A, an.B_u, id.dt), zr = discretize_zoh(an.A, Bra, id.dt);
  const int H = std::max(2 * kStates, static_cast<int>(std::lround(opt.horizon_s / id.dt)));
  const Eigen::MatrixXd Ka = state_impulses(zu.Ad, zu.Bd, H), Ki = state_impulses(id.A, id.B, H);
  const StateMap map = fit_state_map(Ki, Ka);
  const Eigen::MatrixXd& T = map.T;
  out.rail_map_residual = map.residual.norm() / Ki.norm();

  // the completed model: [u, x_r] in, [x_c; identified outputs] out
  const long ny = id.C.rows();
  DiscreteStateSpace& m = out.model;
  m.dt = id.dt;
  m.A = id.A;
  m.B.resize(n, 8);
  m.B << id.B, T * zr.Bd;
  m.C.resize(ny + 1, n);
  if (opt.x_c_from == ModelCompletionOptions::XcFrom::AnalyticStructure) {
    // x_c of the analytic model carried by T: C_x T = e_xc in least squares (minimum norm)
    const StateSpace ax = make_state_space(p, {Output::CarDisplacement});
    const Eigen::MatrixXd Tt = T.transpose();
    m.C << Tt.completeOrthogonalDecomposition().solve(ax.C.transpose()).transpose(), id.C;
  } else {
    m.C << Cxc, id.C;
  }
  // a velocity that jumps with u (C_x Bc), against the acceleration over one sample (C_x Ac Bc dt)
  const Eigen::RowVectorXd Cx = m.C.row(0);
  const double a_from_u = (Cx * cm.Ac * cm.Bc).norm() * id.dt;
  out.x_c_direct_residual = a_from_u > 0 ? (Cx * cm.Bc).norm() / a_from_u : 0;
  m.D = Eigen::MatrixXd::Zero(ny + 1, 8);
  m.D.block(1, 0, ny, 4) = id.D;
  // the rail's direct part C G_v: only the accelerations see it (positions and gaps do not)
  const int it = name_index(outputs, "theta_ddot");
  m.D.block(1 + ia, 4, 1, 4) = an.C.row(0) * Gv;
  if (it >= 0) m.D.block(1 + it, 4, 1, 4) = an.C.row(1) * Gv;
  if (opt.block_mean_subsample_s > 0) {
    // in the block means' form, as the identified rows are: x_c's row c M and
    // feedthrough c S (the double integral of a block-mean a_com is the first
    // already), and every row's rail feedthrough d + c S, c the row read as a
    // point sample (model_resampling.h)
    const BlockMeanReading b = block_mean_reading(to_continuous(m), m.dt, opt.block_mean_subsample_s);
    const bool x_c_in_points = opt.x_c_from == ModelCompletionOptions::XcFrom::AnalyticStructure;
    Eigen::MatrixXd Cp = m.C * b.M.inverse();
    if (x_c_in_points) Cp.row(0) = m.C.row(0);
    const Eigen::MatrixXd CS = Cp * b.S;
    m.D.row(0).head(4) = CS.row(0).head(4);
    m.D.rightCols(4) += CS.rightCols(4);
    if (x_c_in_points) m.C.row(0) = m.C.row(0) * b.M;
  }
  out.outputs = {"x_c"};
  out.outputs.insert(out.outputs.end(), outputs.begin(), outputs.end());
  return out;
}

}  // namespace elevsim
