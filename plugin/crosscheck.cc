#include "plugin/crosscheck.h"

#include <cmath>

#include "controllers/model/car_state_space.h"
#include "controllers/model/linear_simulator.h"
#include "plugin/engine_linearization.h"
#include "plugin/engine_simulation.h"
#include "plugin/rail_sources.h"

namespace elevsim {

std::vector<Mode> engine_modes(const EngineModel& engine, std::string* method) {
  // s = ln(z) / dt maps the one-step transition back to continuous time
  const EngineLinearization lin = linearize_engine(engine);
  if (method) *method = lin.method;
  return discrete_modes(lin.A, lin.dt);
}

std::vector<Mode> analytic_modes(const EngineModel& engine) {
  return continuous_modes(make_state_space(engine.parameters()).A);
}

namespace {

struct Response {
  std::vector<double> t, a_engine, a_analytic, theta;
  double nrmse = 0, theta_max = 0, x_max = 0;
};

Response respond(const EngineModel& engine, const RailExcitation& rail, double duration) {
  SimulationOptions so;
  so.duration_s = duration;
  so.sample_rate_hz = 1.0 / engine.timestep();  // every physics step
  // the amplitude sweep drives the car far beyond any ride on purpose (the
  // small-angle limit of the linear model): no travel bounds, only the engine's
  // own divergence checks
  so.bounds = {1e9, 1e9, 1e9};
  const Table ts = simulate_engine(engine, nullptr, rail, so);

  // the same rail into the analytic model, read at kSubsteps points per physics
  // step and linear between them: RK4 reads the rail itself at its stage
  // times, so a reference that interpolated the rail between the engine's
  // samples would carry an error of its own (at 1 ms, (2 pi 30 Hz h)^2 / 8 of
  // the rail's top band: an NRMSE of 1.4e-3, four times the 0.5 ms one)
  constexpr int kSubsteps = 10;
  const StateSpace ss = make_state_space(engine.parameters(), {Output::CarAcceleration});
  const size_t n = ts.rows();
  const double h = engine.timestep() / kSubsteps;
  const auto& t_engine = ts.column("t");
  const size_t fine = (n - 1) * kSubsteps + 1;
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(fine, kRailInputs + kForceInputs);
  RailSample sample;
  for (size_t k = 0; k < fine; ++k) {
    rail.at(t_engine[0] + h * static_cast<double>(k), sample);
    for (int i = 0; i < 4; ++i) {
      w(k, i) = sample.x[i];
      w(k, 4 + i) = sample.v[i];
    }
  }
  const Eigen::MatrixXd y_fine = simulate_foh(ss, w, h);
  Eigen::VectorXd y(n);
  for (size_t k = 0; k < n; ++k) y(k) = y_fine(k * kSubsteps, 0);

  Response r;
  r.t = ts.column("t");
  r.a_engine = ts.column("a_com");
  r.a_analytic.assign(y.data(), y.data() + n);
  double se = 0, ss2 = 0;
  for (size_t k = 0; k < n; ++k) {
    se += std::pow(r.a_engine[k] - r.a_analytic[k], 2);
    ss2 += r.a_engine[k] * r.a_engine[k];
    r.theta_max = std::max(r.theta_max, std::abs(ts.column("theta")[k]));
    r.x_max = std::max(r.x_max, std::abs(ts.column("x_c")[k]));
  }
  r.nrmse = ss2 > 0 ? std::sqrt(se / ss2) : 0.0;
  return r;
}

Table as_table(const Response& r) {
  Table t;
  t.add("t", r.t);
  t.add("a_engine", r.a_engine);
  t.add("a_analytic", r.a_analytic);
  return t;
}

}  // namespace

CrosscheckResult run_crosscheck(const EngineModel& engine, const RailExcitation& rail, const CrosscheckOptions& opt) {
  CrosscheckResult res;
  res.analytic = analytic_modes(engine);
  res.engine = engine_modes(engine, &res.engine_modes_method);
  for (size_t k = 0; k < opt.amplitude_scales.size(); ++k) {
    const double scale = opt.amplitude_scales[k];
    const ScaledRail scaled(rail, scale);
    const Response r = respond(engine, scaled, opt.duration_s);
    res.sweep.push_back({scale, r.theta_max, r.x_max, r.nrmse});
    if (k == 0) {
      res.acceleration_nrmse = r.nrmse;
      res.response = as_table(r);
    }
    if (k + 1 == opt.amplitude_scales.size()) res.large = as_table(r);
  }
  return res;
}

nlohmann::json to_json(const CrosscheckResult& r, const EngineModel& engine) {
  nlohmann::json j;
  j["load"] = engine.load_name();
  j["model"] = engine.source();
  j["car_mass_kg"] = engine.parameters().m_c;
  j["car_inertia_kgm2"] = engine.parameters().I_c;
  j["timestep_s"] = engine.timestep();
  j["integrator"] = engine.model()->opt.integrator == mjINT_RK4 ? "RK4" : "Euler";
  j["engine_modes_method"] = r.engine_modes_method;
  nlohmann::json modes = nlohmann::json::array();
  for (size_t i = 0; i < r.analytic.size() && i < r.engine.size(); ++i) {
    modes.push_back({{"analytic_hz", r.analytic[i].frequency_hz},
                     {"analytic_zeta", r.analytic[i].zeta},
                     {"engine_hz", r.engine[i].frequency_hz},
                     {"engine_zeta", r.engine[i].zeta}});
  }
  j["modes"] = modes;
  j["acceleration_nrmse"] = r.acceleration_nrmse;
  nlohmann::json sweep = nlohmann::json::array();
  for (const auto& p : r.sweep)
    sweep.push_back({{"rail_scale", p.scale},
                     {"theta_max_rad", p.theta_max_rad},
                     {"x_max_m", p.x_max_m},
                     {"acceleration_nrmse", p.acceleration_nrmse}});
  j["amplitude_sweep"] = sweep;
  return j;
}

}  // namespace elevsim
