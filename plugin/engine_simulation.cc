#include "plugin/engine_simulation.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/input_error.h"
#include "controllers/model/car_state_space.h"
#include "controllers/model/integrator_stability.h"

namespace elevsim {

const std::vector<std::string>& timeseries_columns() {
  static const std::vector<std::string> c = {"t",
                                             "x_c",
                                             "theta",
                                             "a_com",
                                             "a_floor",
                                             "theta_ddot",
                                             "x1",
                                             "x2",
                                             "x3",
                                             "x4",
                                             "xr1",
                                             "xr2",
                                             "xr3",
                                             "xr4",
                                             "vr1",
                                             "vr2",
                                             "vr3",
                                             "vr4",
                                             "u1",
                                             "u2",
                                             "u3",
                                             "u4",
                                             "v_c",
                                             "theta_dot",
                                             "a_com_sensor",
                                             "a_floor_sensor",
                                             "gap1",
                                             "gap2",
                                             "gap3",
                                             "gap4",
                                             "power"};
  return c;
}

std::string timeseries_unit(const std::string& c) {
  if (c == "t") return "s";
  if (c == "power") return "W";
  if (c == "m_c_estimate") return "kg";
  if (c == "I_c_estimate") return "kg m^2";
  if (c == "rls_error_theta") return "rad";
  if (c == "rls_error_xddot_c") return "m/s^2";
  if (c == "rls_error_theta_ddot") return "rad/s^2";
  if (c == "theta") return "rad";
  if (c == "theta_dot") return "rad/s";
  if (c == "theta_ddot") return "rad/s^2";
  if (c.rfind("a_", 0) == 0) return "m/s^2";
  if (c[0] == 'u') return "N";
  if (c.rfind("vr", 0) == 0 || c == "v_c" || c == "v_z") return "m/s";
  return "m";
}

void check_timestep_stability(const EngineModel& engine) {
  const mjModel* m = engine.model();
  const double h = m->opt.timestep;
  const Integrator method = m->opt.integrator == mjINT_RK4 ? Integrator::Rk4 : Integrator::SemiImplicitEuler;
  const StabilityCheck c = check_integrator_stability(make_state_space(engine.parameters()).A, h, method);
  if (c.stable) return;
  char msg[400];
  std::snprintf(msg, sizeof msg,
                "the timestep %g s is too long for the car's stiffest mode at %.4g Hz: %s is stable only below "
                "%.4g Hz at this step (the longest stable timestep for this car is %.3g s); lower the timestep in "
                "the MJCF, or check --mass and --inertia",
                h, c.stiffest_hz, method == Integrator::Rk4 ? "RK4" : "semi-implicit Euler", c.limit_hz,
                c.largest_stable_h);
  throw SimulationError(msg);
}

namespace {

void check_bounds(const mjtNum* sd, const EngineIndices& x, const RailSample& r, const PhysicalBounds& b, double t) {
  char at[48];
  std::snprintf(at, sizeof at, " at t = %.4f s", t);
  auto out = [&](double v, double limit, const char* what, const char* unit) {
    if (std::abs(v) > limit)
      throw SimulationError(std::string(what) + " " + std::to_string(v) + " " + unit + at + " is beyond the bound " +
                            std::to_string(limit) + " " + unit + " a guided car cannot leave: the run diverged");
  };
  out(sd[x.s_tilt], b.tilt_rad, "the car tilt theta", "rad");
  for (int i = 0; i < 4; ++i) {
    out(x.gap_sign[i] * (sd[x.s_gap[i]] - x.gap_rest[i]), b.gap_m, "a roller's gap to the car", "m");
    out(sd[x.s_roller_x[i]] - r.x[i], b.contact_m, "a roller's displacement against its rail", "m");
  }
}

}  // namespace

Table simulate_engine(const EngineModel& engine, Controller* controller, const RailExcitation& rail,
                      const SimulationOptions& opt) {
  const mjModel* m = engine.model();
  const double h = engine.timestep();
  // a load change needs a model of its own: the shared one may serve other runs
  ModelPtr own;
  long change_step = -1;
  if (opt.load_change.time_s >= 0) {
    if (!(opt.load_change.mass_kg > 0 && opt.load_change.inertia_kgm2 > 0))
      throw InputError::about_fields("{load_change}: the new mass and inertia must be positive");
    if (!(opt.load_change.time_s < opt.duration_s))
      throw InputError::about_fields("{load_change} must be inside the run (s)");
    own.reset(mj_copyModel(nullptr, m));
    m = own.get();
    change_step = std::lround(opt.load_change.time_s / h);
  }
  if (!(opt.duration_s > 0)) throw InputError::about_fields("{duration_s} must be positive (s)");
  const double ratio = 1.0 / (opt.sample_rate_hz * h);
  if (!(opt.sample_rate_hz > 0) || ratio < 1 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6)
    throw InputError::about_fields("{sample_rate_hz}: 1/rate must be a multiple of the timestep " + std::to_string(h) +
                                   " s");
  const long every = std::lround(ratio);
  const long steps = std::lround(opt.duration_s / h);
  if (opt.check_stability) check_timestep_stability(engine);

  DataPtr data = engine.make_data();
  mjData* d = data.get();
  ControllerHost host(engine, d, controller, rail, opt.host);

  const auto& names = timeseries_columns();
  std::vector<std::vector<double>> col(names.size());
  col.resize(names.size() + opt.extra.size());
  for (auto& c : col) c.reserve(steps / every + 1);
  const EngineIndices& x = engine.idx();
  RailSample r;
  for (long s = 0; s < steps; ++s) {
    if (s == change_step) {
      // the car body gets the new mass and inertia (same principal axes); the
      // derived constants are recomputed on a scratch mjData, this run's state is kept
      mjModel* mm = own.get();
      const int car = x.car_body;
      const double I0 = mm->body_inertia[3 * car + 1];
      mm->body_mass[car] = opt.load_change.mass_kg;
      for (int k = 0; k < 3; ++k) mm->body_inertia[3 * car + k] *= opt.load_change.inertia_kgm2 / I0;
      DataPtr scratch(mj_makeData(mm));
      mj_setConst(mm, scratch.get());
    }
    mj_step(m, d);  // forward at t = s h (sensors), then integrate to (s + 1) h
    // MuJoCo's reset on a bad state also zeroes the time: a step that does not
    // end at (s + 1) h was reset, whatever the warning counters say
    if (std::abs(d->time - (s + 1) * h) > 0.25 * h)
      throw SimulationError("MuJoCo reset the state at t = " + std::to_string(s * h) +
                            " s (a bad position, velocity or acceleration): the run diverged");
    check_engine_state(m, d, s * h);
    if (s % every == 0) {
      const double t = s * h;
      const mjtNum* sd = d->sensordata;
      rail.at(t, r);
      check_bounds(sd, x, r, opt.bounds, t);
      size_t k = 0;
      auto put = [&](double v) { col[k++].push_back(v); };
      put(t);
      put(sd[x.s_car_x]);
      put(sd[x.s_tilt]);
      put(sd[x.s_linacc_com]);
      put(sd[x.s_linacc_floor]);
      put(sd[x.s_tilt_acc + 1]);
      for (int i = 0; i < 4; ++i) put(sd[x.s_roller_x[i]]);
      for (int i = 0; i < 4; ++i) put(r.x[i]);
      for (int i = 0; i < 4; ++i) put(r.v[i]);
      for (int i = 0; i < 4; ++i) put(sd[x.s_force[i]]);
      put(sd[x.s_car_v]);
      put(sd[x.s_tilt_rate + 1]);
      put(sd[x.s_acc_com]);
      put(sd[x.s_acc_floor]);
      for (int i = 0; i < 4; ++i) put(x.gap_sign[i] * (sd[x.s_gap[i]] - x.gap_rest[i]));
      double power = 0;  // sum of |u_i v_i|, v_i the actuator's stroke rate
      for (int i = 0; i < 4; ++i)
        power += std::abs(d->actuator_force[x.act_guide[i]] * d->actuator_velocity[x.act_guide[i]]);
      put(power);
      for (const ExtraColumn& e : opt.extra) put(e.value());
    }
    if (opt.progress && s % 2000 == 0) opt.progress(static_cast<double>(s) / steps);
  }
  if (opt.progress) opt.progress(1.0);
  if (opt.warnings) *opt.warnings = engine_warnings(d);
  Table t;
  for (size_t j = 0; j < names.size(); ++j) t.add(names[j], std::move(col[j]));
  for (size_t j = 0; j < opt.extra.size(); ++j) t.add(opt.extra[j].name, std::move(col[names.size() + j]));
  return t;
}

}  // namespace elevsim
