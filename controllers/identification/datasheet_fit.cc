#include "controllers/identification/datasheet_fit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

#include "controllers/model/car_state_space.h"
#include "controllers/model/discretization.h"

namespace elevsim {

const std::array<const char*, kFittedParameters> kFittedParameterKeys = {"mass", "inertia", "k1", "k2", "c1", "c2"};

CarParameters scaled_car(const CarParameters& drawing, const std::array<double, kFittedParameters>& f) {
  CarParameters p = drawing;
  p.m_c *= f[0];
  p.I_c *= f[1];
  for (int i = 0; i < kShoes; ++i) {
    p.k1[i] *= f[2];
    p.k2[i] *= f[3];
    p.c1[i] *= f[4];
    p.c2[i] *= f[5];
  }
  return p;
}

namespace {

// an identified output the analytic car has: its row and how to form it
struct Matched {
  int row;
  std::vector<std::pair<Output, double>> terms;  // sum of coefficient x analytic output
};

// the identified outputs the analytic car gives: theta, theta_dot, a_com,
// theta_ddot, and the gaps gap_i = x_i - x_c - h_i theta (m)
std::vector<Matched> matched_outputs(const std::vector<std::string>& outputs, const CarParameters& p) {
  std::vector<Matched> m;
  for (size_t r = 0; r < outputs.size(); ++r) {
    const std::string& n = outputs[r];
    const int row = static_cast<int>(r);
    if (n == "theta") m.push_back({row, {{Output::Tilt, 1}}});
    if (n == "theta_dot") m.push_back({row, {{Output::TiltRate, 1}}});
    if (n == "a_com") m.push_back({row, {{Output::CarAcceleration, 1}}});
    if (n == "theta_ddot") m.push_back({row, {{Output::TiltAcceleration, 1}}});
    for (int i = 0; i < kShoes; ++i)
      if (n == "gap" + std::to_string(i + 1))
        m.push_back({row,
                     {{static_cast<Output>(static_cast<int>(Output::Shoe1) + i), 1},
                      {Output::CarDisplacement, -1},
                      {Output::Tilt, -p.h[i]}}});
  }
  return m;
}

const std::vector<Output> kAnalyticOutputs = {Output::CarDisplacement,
                                              Output::Tilt,
                                              Output::TiltRate,
                                              Output::CarAcceleration,
                                              Output::TiltAcceleration,
                                              Output::Shoe1,
                                              Output::Shoe2,
                                              Output::Shoe3,
                                              Output::Shoe4};

// the output error of the analytic car at the factors exp(x) against the
// identified model's force responses, as residuals: per matched output, its
// entries h_an - h_id weighted by 1 / (|h_id| sqrt(outputs)), so that their
// squares sum to J
struct OutputError {
  typedef double Scalar;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  typedef Eigen::VectorXd InputType;
  typedef Eigen::VectorXd ValueType;
  typedef Eigen::MatrixXd JacobianType;

  const std::vector<Eigen::MatrixXd>* identified = nullptr;  // rows: the matched outputs
  const std::vector<Matched>* matched = nullptr;
  const CarParameters* drawing = nullptr;
  double dt = 0;
  Eigen::VectorXd weight;               // per matched output
  const Eigen::MatrixXd* Ki = nullptr;  // the identified state impulse responses, [B, A B, ...]
  double output_weight = 0;             // w of the output error against the map's residual

  int inputs() const { return kFittedParameters; }
  int outputs_values() const { return static_cast<int>(identified->size() * matched->size() * kShoes); }
  int values() const { return outputs_values() + static_cast<int>(Ki->size()); }

  // x: the factors' logarithms, held within +-log(kMaxFactor)
  static std::array<double, kFittedParameters> factors(const Eigen::VectorXd& x) {
    const double b = std::log(kMaxFactor);
    std::array<double, kFittedParameters> f{};
    for (int j = 0; j < kFittedParameters; ++j) f[j] = std::exp(std::clamp(x[j], -b, b));
    return f;
  }
  void residuals(const CarParameters& p, Eigen::VectorXd& r) const {
    const StateSpace c = make_state_space(p, kAnalyticOutputs);
    const ZohSystem z = discretize_zoh(c.A, c.B_u, dt);
    const auto n = static_cast<Eigen::Index>(matched->size());
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, c.A.rows()), D = Eigen::MatrixXd::Zero(n, kShoes);
    for (Eigen::Index i = 0; i < n; ++i)
      for (const auto& [o, w] : (*matched)[i].terms) {
        const auto at = std::find(kAnalyticOutputs.begin(), kAnalyticOutputs.end(), o) - kAnalyticOutputs.begin();
        C.row(i) += w * c.C.row(at);
        D.row(i) += w * c.D_u.row(at);
      }
    const auto h = DiscreteStateSpace{z.Ad, z.Bd, C, D, dt}.markov(static_cast<int>(identified->size()));
    r.resize(values());
    Eigen::Index at = 0;
    const double sw = std::sqrt(output_weight);
    for (size_t k = 0; k < h.size(); ++k) {
      const Eigen::MatrixXd e = sw * weight.asDiagonal() * (h[k] - (*identified)[k]);
      for (Eigen::Index i = 0; i < e.rows(); ++i)
        for (Eigen::Index j = 0; j < e.cols(); ++j) r[at++] = e(i, j);
    }
    // the map's residual (Ki - T Ka) / |Ki| (as the completion fits T)
    const Eigen::MatrixXd Ka = state_impulses(z.Ad, z.Bd, static_cast<int>(Ki->cols() / kShoes));
    const Eigen::MatrixXd E = fit_state_map(*Ki, Ka).residual / Ki->norm();
    r.segment(at, E.size()) = Eigen::Map<const Eigen::VectorXd>(E.data(), E.size());
  }
  // the output error alone (J), of the residuals r
  double output_error(const Eigen::VectorXd& r) const {
    return output_weight > 0 ? r.head(outputs_values()).squaredNorm() / output_weight : 0.0;
  }
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& r) const {
    residuals(scaled_car(*drawing, factors(x)), r);
    if (!r.allFinite()) r.setConstant(1e3);
    return 0;
  }
};

}  // namespace

DatasheetFit fit_datasheet(const DiscreteStateSpace& identified, const std::vector<std::string>& outputs,
                           const CarParameters& drawing, const DatasheetFitOptions& opt) {
  if (!(opt.output_weight > 0)) throw std::invalid_argument("the datasheet fit's output weight must be positive");
  DatasheetFit fit;
  // the drawing's own residual (and the errors of a model the completion cannot take, at once)
  fit.residual_datasheet = complete_for_im_smc(identified, outputs, drawing, opt.completion).rail_map_residual;
  const std::vector<Matched> matched = matched_outputs(outputs, drawing);
  if (matched.empty()) throw std::invalid_argument("the datasheet fit needs theta, a_com, theta_ddot or a gap");
  Eigen::MatrixXd C(matched.size(), identified.C.cols()), D(matched.size(), kShoes);
  for (size_t r = 0; r < matched.size(); ++r) {
    C.row(r) = identified.C.row(matched[r].row);
    D.row(r) = identified.D.row(matched[r].row).leftCols(kShoes);
  }
  const int count = std::max(2, static_cast<int>(std::lround(opt.horizon_s / identified.dt)));
  const auto h = DiscreteStateSpace{identified.A, identified.B.leftCols(kShoes), C, D, identified.dt}.markov(count);
  Eigen::VectorXd norm2 = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(matched.size()));
  for (const auto& m : h) norm2 += m.rowwise().squaredNorm();
  const Eigen::MatrixXd Ki = state_impulses(identified.A, identified.B.leftCols(kShoes), count);
  const OutputError oe{&h,
                       &matched,
                       &drawing,
                       identified.dt,
                       (norm2 * static_cast<double>(matched.size())).cwiseSqrt().cwiseInverse(),
                       &Ki,
                       opt.output_weight};
  Eigen::VectorXd r;
  oe.residuals(drawing, r);
  const double cost_datasheet = r.squaredNorm();
  fit.error_datasheet = oe.output_error(r);
  Eigen::NumericalDiff<OutputError> diff(oe);
  Eigen::LevenbergMarquardt<Eigen::NumericalDiff<OutputError>> lm(diff);
  lm.parameters.maxfev = static_cast<Eigen::Index>(opt.max_evaluations);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(kFittedParameters);  // from the drawing
  lm.minimize(x);
  fit.evaluations = static_cast<int>(lm.nfev);
  oe(x, r);
  fit.factor.fill(1.0);
  fit.error_fitted = fit.error_datasheet;
  if (r.squaredNorm() < cost_datasheet) {  // else the drawing is kept
    fit.factor = OutputError::factors(x);
    fit.error_fitted = oe.output_error(r);
  }
  fit.fitted = scaled_car(drawing, fit.factor);
  auto per_output = [&](const CarParameters& p) {  // r's squares summed per output, times their count
    oe.residuals(p, r);
    std::vector<double> e(matched.size(), 0.0);
    for (Eigen::Index k = 0; k < oe.outputs_values(); ++k)
      e[(k / kShoes) % matched.size()] += r[k] * r[k] * matched.size() / oe.output_weight;
    return e;
  };
  for (const auto& m : matched) fit.outputs.push_back(outputs[m.row]);
  fit.output_error_datasheet = per_output(drawing);
  fit.output_error_fitted = per_output(fit.fitted);
  fit.residual_fitted = complete_for_im_smc(identified, outputs, fit.fitted, opt.completion).rail_map_residual;
  return fit;
}

}  // namespace elevsim
