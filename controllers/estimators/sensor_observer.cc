#include "controllers/estimators/sensor_observer.h"

#include <cmath>
#include <stdexcept>

#include "controllers/instrumentation.h"

namespace elevsim {

SensorObserverModel with_sensor_lowpasses(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Bu,
                                          const Eigen::MatrixXd& Br, const Eigen::MatrixXd& C, const Eigen::MatrixXd& D,
                                          const std::vector<double>& corner_hz, double dt, const Eigen::MatrixXd& Dr) {
  const int nz = static_cast<int>(A.rows()), ny = static_cast<int>(C.rows()), nu = static_cast<int>(Bu.cols());
  if (A.cols() != nz || Bu.rows() != nz || Br.rows() != nz || C.cols() != nz || D.rows() != ny || D.cols() != nu ||
      static_cast<int>(corner_hz.size()) != ny || (Dr.size() > 0 && (Dr.rows() != ny || Dr.cols() != Br.cols())))
    throw std::invalid_argument("with_sensor_lowpasses: the model's sizes do not agree");
  std::vector<int> rows;
  for (int r = 0; r < ny; ++r)
    if (corner_hz[r] > 0) rows.push_back(r);
  SensorObserverModel m;
  m.model_states = nz;
  m.filtered = static_cast<int>(rows.size());
  const int nf = m.filtered, na = nz + 2 * nf;
  m.A = Eigen::MatrixXd::Zero(na, na);
  m.Bu = Eigen::MatrixXd::Zero(na, nu);
  m.Eu = Eigen::MatrixXd::Zero(na, nu);
  m.Br = Eigen::MatrixXd::Zero(na, Br.cols());
  m.A.topLeftCorner(nz, nz) = A;
  m.Bu.topRows(nz) = Bu;
  m.Br.topRows(nz) = Br;
  m.C = Eigen::MatrixXd::Zero(ny, na);
  m.C.leftCols(nz) = C;
  m.D = D;
  if (Dr.size() > 0) m.Dr = Dr;
  for (int j = 0; j < nf; ++j) {
    const int r = rows[j], p = nz + j, q = nz + nf + j;
    const FirstOrderLowPass f(corner_hz[r], dt);
    const double a = f.decay(), wq = f.weight_previous(), wx = f.weight_now();
    // y_k = a p + (c - a) q + (1 - c) (C_r z_k + D_r u_{k-1})
    m.C.row(r).setZero();
    m.C.row(r).head(nz) = wx * C.row(r);
    m.C(r, p) = a;
    m.C(r, q) = wq;
    m.D.row(r) = wx * D.row(r);
    // p <- y_k, q <- x_k: both from zeta_k and u_{k-1} (and the tick's rail r_k)
    m.A.row(p) = m.C.row(r);
    m.Eu.row(p) = m.D.row(r);
    m.A.row(q).head(nz) = C.row(r);
    m.Eu.row(q) = D.row(r);
    if (Dr.size() > 0) {
      m.Dr.row(r) = wx * Dr.row(r);
      m.Br.row(p) = m.Dr.row(r);
      m.Br.row(q) = Dr.row(r);
    }
  }
  return m;
}

SensorObserverModel with_sensor_offsets(SensorObserverModel m, const std::vector<double>& offset_sd) {
  const int ny = static_cast<int>(m.C.rows());
  if (static_cast<int>(offset_sd.size()) != ny)
    throw std::invalid_argument("with_sensor_offsets: one offset per measured row");
  if (!m.offset_sd.empty()) throw std::invalid_argument("with_sensor_offsets: the model has its offsets");
  std::vector<int> rows;
  for (int r = 0; r < ny; ++r)
    if (offset_sd[r] > 0) rows.push_back(r);
  if (rows.empty()) return m;
  const int n0 = m.states(), nb = static_cast<int>(rows.size()), na = n0 + nb;
  auto grow = [&](Eigen::MatrixXd& M, int rows_, int cols_) {
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(rows_, cols_);
    G.topLeftCorner(M.rows(), M.cols()) = M;
    M = std::move(G);
  };
  grow(m.A, na, na);
  grow(m.Bu, na, m.Bu.cols());
  grow(m.Eu, na, m.Eu.cols());
  grow(m.Br, na, m.Br.cols());
  grow(m.C, ny, na);  // Dr: the offsets do not see the rail
  for (int j = 0; j < nb; ++j) {
    m.A(n0 + j, n0 + j) = 1;   // constant over a run
    m.C(rows[j], n0 + j) = 1;  // added to its row
    m.offset_sd.push_back(offset_sd[rows[j]]);
  }
  return m;
}

void add_offset_walk(const SensorObserverModel& m, double dt, Eigen::MatrixXd& scaled_W) {
  const int nb = static_cast<int>(m.offset_sd.size()), n0 = m.states() - nb;
  for (int j = 0; j < nb; ++j) scaled_W(n0 + j, n0 + j) += dt / kBiasWalk_s;
}

Eigen::VectorXd observer_state_scale(const SensorObserverModel& m, const Eigen::VectorXd& model_scale) {
  const int nz = m.model_states, nf = m.filtered;
  if (model_scale.size() != nz) throw std::invalid_argument("observer_state_scale: one scale per model state");
  Eigen::VectorXd t(m.states());
  t.head(nz) = model_scale;
  const int nb = static_cast<int>(m.offset_sd.size());
  for (int j = 0; j < nb; ++j) t(nz + 2 * nf + j) = m.offset_sd[j];
  for (int j = 0; j < nf; ++j) {
    // the row this state copies: the q state's row of A is C_r
    const double s = m.A.row(nz + nf + j).head(nz).cwiseProduct(model_scale.transpose()).norm();
    t(nz + j) = t(nz + nf + j) = s > 0 ? s : 1.0;
  }
  return t;
}

SensorObserver::SensorObserver(SensorObserverModel m, Eigen::MatrixXd L, Eigen::MatrixXd M)
    : m_(std::move(m)), L_(std::move(L)), M_(std::move(M)) {
  if (L_.rows() != m_.states() || L_.cols() != m_.C.rows() ||
      (M_.size() > 0 && (M_.rows() != L_.rows() || M_.cols() != L_.cols())))
    throw std::invalid_argument("SensorObserver: the gain's size is not the model's");
  prior_.setZero(m_.states());
  post_.setZero(m_.states());
  e_.setZero(m_.C.rows());
  u_prev_.setZero(m_.Bu.cols());
}

void SensorObserver::reset() {
  prior_.setZero();
  post_.setZero();
  e_.setZero();
  u_prev_.setZero();
}

const Eigen::VectorXd& SensorObserver::correct(const Eigen::VectorXd& y) {
  e_.noalias() = y - m_.C * prior_;
  e_.noalias() -= m_.D * u_prev_;
  post_ = prior_;
  post_.noalias() += L_ * e_;
  return post_;
}

void SensorObserver::predict(const Eigen::VectorXd& u) {
  prior_.noalias() = m_.A * post_;
  prior_.noalias() += m_.Bu * u;
  if (m_.filtered > 0) prior_.noalias() += m_.Eu * u_prev_;
  if (M_.size() > 0) prior_.noalias() += M_ * e_;  // the rail's part of the tick's innovation
  u_prev_ = u;
}

}  // namespace elevsim
