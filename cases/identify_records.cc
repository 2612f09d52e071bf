#include "cases/identify_records.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/csv_table.h"
#include "analysis/decimation.h"
#include "common/input_error.h"

namespace elevsim {

namespace {

uint64_t validation_seed(const IdentifyRequest& a) { return a.validation_seed ? a.validation_seed : a.rail.seed + 1; }

}  // namespace

const ExperimentEntry& chosen_experiment(IdentifyRequest& a) {
  if (a.sample_time_s > 0) throw InputError::about_fields("{sample_time_s} is for a record ({data})");
  a.exp.experiment = parse_experiment(a.experiment);
  const ExperimentEntry& ex = experiment_entry(a.exp.experiment);
  if (!ex.rail_measured) {
    if (a.inputs_given && a.inputs != "u")
      throw InputError::about_fields("{inputs} " + InputError::literal(a.inputs) + ": the " + ex.name +
                                     " experiment's inputs are the forces u alone "
                                     "(the rail is " +
                                     (ex.rail_moves ? "not measured" : "still") + ")");
    a.inputs = "u";
  }
  if (a.inputs != "u,xr" && a.inputs != "xr,u" && a.inputs != "u" && a.inputs != "xr")
    throw InputError::about_fields("{inputs}: use u,xr (forces and rail, default), u or xr");
  if (a.sensors_given && !ex.through_sensors)
    throw InputError::about_fields("{sensors} and {sensor_bias} are for {experiment} installation (the " +
                                   std::string(ex.name) +
                                   " experiment records the signals of its own, documented in {noise_scale})");
  if (ex.through_sensors) {
    const SensorSet& set = sensor_set(a.sensors);
    a.exp.sensors.set = set.name;
    static_cast<SensorDensities&>(a.exp.sensors.noise) = set.density.scaled(a.exp.noise_scale);
    a.exp.sensors.noise.on = a.exp.noise_scale > 0;
    a.exp.sensors.noise.bias = a.sensor_bias ? set.bias : SensorBias{};
    a.exp.sensors.response = set.response;
  }
  a.exp.forces = a.inputs.find('u') != std::string::npos;
  a.exp.rail = a.inputs.find("xr") != std::string::npos;
  if (validation_seed(a) == a.rail.seed) throw InputError::about_fields("{validation_seed} must differ from {seed}");
  if (!(a.warmup_s >= 0 && a.warmup_s + 5 < a.validation_duration_s))
    throw InputError::about_fields("{validation_duration_s} must exceed {warmup_s} by at least 5 s");
  return ex;
}

namespace {

// identification.json's validation: the validation run's seed, length and
// window, and the sensors it read through (or the noise of its own signals)
nlohmann::json validation_json(const IdentifyRequest& a, const ExperimentEntry& ex, uint64_t vseed) {
  nlohmann::json v = {{"seed", vseed}, {"duration_s", a.validation_duration_s}, {"warmup_s", a.warmup_s}};
  if (ex.through_sensors) {
    v["sensors"] = {
        {"set", a.exp.sensors.set}, {"noise_scale", a.exp.noise_scale}, {"offsets", a.sensor_bias ? "on" : "off"}};
  } else {
    v["sensor_noise_rms"] = {{"x_c_m", kSensorNoiseRms[0] * a.exp.noise_scale},
                             {"theta_rad", kSensorNoiseRms[1] * a.exp.noise_scale},
                             {"a_com_m_s2", kSensorNoiseRms[2] * a.exp.noise_scale},
                             {"theta_ddot_rad_s2", kSensorNoiseRms[3] * a.exp.noise_scale}};
  }
  return v;
}

// a comma-separated list of column names; `field` names it in a message
std::vector<std::string> names_list(const std::string& s, const char* field) {
  std::vector<std::string> v;
  size_t b = 0;
  while (b <= s.size()) {
    const size_t e = std::min(s.find(',', b), s.size());
    if (e == b)
      throw InputError::about_fields("{" + std::string(field) + "}: an empty column name in '" +
                                     InputError::literal(s) + "'");
    v.push_back(s.substr(b, e - b));
    b = e + 1;
  }
  return v;
}

// The record's sample time: its time column's (time_column, else the first
// column), or sample_time_s for a record without one. Never exp.dt.
struct TimeBase {
  double ts = 0;  // the record's sample time (s)
  int m = 1;      // block means of m samples give the identification sample time m ts
  std::string source;
};

TimeBase time_base(const IdentifyRequest& a, const Table& t) {
  TimeBase b;
  if (a.sample_time_s > 0) {
    if (!a.time_column.empty())
      throw InputError::about_fields(
          "{sample_time_s} is for a record without a time column; {time_column} names one (" +
          InputError::literal(a.time_column) + "): give one or the other");
    b.ts = a.sample_time_s;
    b.source = "--sample-time";  // the flag: identification.json's record_sample_time_from
  } else {
    const std::string tc = a.time_column.empty() ? t.names.at(0) : a.time_column;
    if (!t.has(tc))
      throw InputError::about_fields("{time_column}: " + InputError::literal(a.data + " has no column '" + tc + "'"));
    b.ts = record_sample_time(t.column(tc), t.lines, a.data, tc);
    b.source = "time column '" + tc + "'";
  }
  if (!a.dt_given) return b;
  if (!(a.exp.dt > 0)) throw InputError::about_fields("{dt} must be positive (s)");
  b.m = whole_multiple(a.exp.dt, b.ts);
  char msg[400];
  if (a.exp.dt < b.ts * (1 - kWholeMultipleTolerance)) {
    std::snprintf(msg, sizeof msg, " %g s is shorter than the sample time of %s, %.9g s (%s): ", a.exp.dt,
                  InputError::literal(a.data).c_str(), b.ts, InputError::literal(b.source).c_str());
    throw InputError::about_fields(
        "{dt}" + std::string(msg) + "{dt} decimates, it does not set the sample time" +
        (a.sample_time_s > 0 ? "" : " (a record without a time column takes {sample_time_s})"));
  }
  if (b.m == 0) {
    std::snprintf(msg, sizeof msg,
                  " %g s is not a whole multiple of the sample time of %s, %.9g s (%s; nearest: %.9g or %.9g s)",
                  a.exp.dt, InputError::literal(a.data).c_str(), b.ts, InputError::literal(b.source).c_str(),
                  std::floor(a.exp.dt / b.ts) * b.ts, std::ceil(a.exp.dt / b.ts) * b.ts);
    throw InputError::about_fields("{dt}" + std::string(msg));
  }
  return b;
}

// a record's columns as identification can use them: finite values within
// 1e12 of the units recorded, and no output that is constant (nothing to fit)
void check_record_columns(const ExperimentData& d, const std::string& file) {
  auto check = [&](const Eigen::MatrixXd& M, const std::vector<std::string>& names, const char* field, bool outputs) {
    for (long j = 0; j < M.cols(); ++j) {
      const auto c = M.col(j);
      if (!c.allFinite() || c.cwiseAbs().maxCoeff() > 1e12)
        throw InputError::about_fields("{" + std::string(field) +
                                       "}: " + InputError::literal("column '" + names[j] + "' of " + file) +
                                       " holds values beyond 1e12 (in its own units): not a measurement");
      if (outputs && c.maxCoeff() == c.minCoeff())
        throw InputError::about_fields("{" + std::string(field) +
                                       "}: " + InputError::literal("column '" + names[j] + "' of " + file) +
                                       " is constant: an output with nothing to fit");
    }
  };
  check(d.F, d.input_names, "inputs", false);
  check(d.Y, d.output_names, "data_outputs", true);
}

// the record's columns `inputs` and `data_outputs` name, block-averaged as the
// engine's experiment reduces its record (by tb.m)
ExperimentData recorded_columns(const IdentifyRequest& a, const Table& t, const TimeBase& tb) {
  auto fill = [&](const std::vector<std::string>& cols, const char* field, Eigen::MatrixXd& M,
                  std::vector<std::string>& names) {
    M.resize(t.rows(), cols.size());
    for (size_t j = 0; j < cols.size(); ++j) {
      if (!t.has(cols[j]))
        throw InputError::about_fields("{" + std::string(field) +
                                       "}: " + InputError::literal(a.data + " has no column '" + cols[j] + "'"));
      const auto& c = t.column(cols[j]);
      for (size_t k = 0; k < c.size(); ++k) M(k, j) = c[k];
      names.push_back(cols[j]);
    }
  };
  ExperimentData all;
  all.dt = tb.m * tb.ts;
  const std::vector<std::string> ins = names_list(a.inputs, "inputs"),
                                 outs = names_list(a.data_outputs, "data_outputs");
  for (const auto& o : outs)
    if (std::find(ins.begin(), ins.end(), o) != ins.end())
      throw InputError::about_fields("{data_outputs}: " + InputError::literal("column '" + o + "' of " + a.data) +
                                     " is named in {inputs} too: a column is one or the other");
  fill(ins, "inputs", all.F, all.input_names);
  fill(outs, "data_outputs", all.Y, all.output_names);
  check_record_columns(all, a.data);
  all.F = block_means(all.F, tb.m);
  all.Y = block_means(all.Y, tb.m);
  all.output_units.assign(all.output_names.size(), "as recorded");
  return all;
}

}  // namespace

IdentifyRecords engine_records(const EngineModel& engine, IdentifyRequest& a, const ExperimentEntry& ex,
                               const ProgressReport& progress) {
  const uint64_t vseed = validation_seed(a);
  IdentifyRecords r;
  r.car = engine.parameters();
  r.car_mass_kg = engine.parameters().m_c;
  r.car_inertia_kgm2 = engine.parameters().I_c;
  const auto rail_train = build_rail(a.rail, engine, a.exp.duration_s);
  a.exp.seed = a.rail.seed;
  r.train = run_identification_experiment(engine, *rail_train, a.exp);
  if (progress) progress(0.4);
  RailOptions vr = a.rail;
  vr.seed = vseed;
  ExperimentOptions ve = a.exp;
  ve.seed = vseed;
  ve.duration_s = a.validation_duration_s;
  const auto rail_valid = build_rail(vr, engine, ve.duration_s);
  r.valid = run_identification_experiment(engine, *rail_valid, ve);
  r.table1_from = std::lround(a.warmup_s / r.valid.dt);
  r.validation = validation_json(a, ex, vseed);
  r.describe = "the " + a.car.load.load + " car's validation run (experiment " + ex.name + ", rail " + a.rail.spec +
               ", seed " + std::to_string(vseed) +
               (ex.through_sensors ? ", sensors " + a.exp.sensors.set : std::string(", its own signals")) + ")";
  if (ex.through_sensors) r.sensors = a.exp.sensors.set;
  return r;
}

// a recorded CSV: the first part trains, the last `holdout` validates; the
// identified model runs free over the whole record and is scored on the holdout
IdentifyRecords data_records(const IdentifyRequest& a) {
  if (a.experiment != IdentifyRequest{}.experiment)
    throw InputError::about_fields(
        "{experiment} is for the engine experiment; a record's inputs and outputs are its columns "
        "({inputs}, {data_outputs})");
  if (!a.inputs_given || a.data_outputs.empty())
    throw InputError::about_fields("{data} needs {inputs} COLS and {data_outputs} COLS (comma-separated column names)");
  if (!(a.holdout > 0 && a.holdout < 1)) throw InputError::about_fields("{holdout} must be in (0, 1)");
  bool header = false;
  const Table t = read_csv(a.data, &header);
  if (!header) throw InputError(a.data + ": the first row must name the columns");
  const TimeBase tb = time_base(a, t);
  const ExperimentData all = recorded_columns(a, t, tb);
  const double dt = all.dt;
  const long n = all.F.rows(), split = std::lround(n * (1 - a.holdout));
  if (split < 200 || n - split < 100)
    throw InputError(a.data + ": " + std::to_string(n) + " samples" +
                     (tb.m > 1 ? " after decimation by " + std::to_string(tb.m) : std::string()) +
                     " are too few (at least 200 to train and 100 to validate with --holdout " +
                     std::to_string(a.holdout) + ")");
  IdentifyRecords r;
  r.train.dt = dt;
  r.train.F = all.F.topRows(split);
  r.train.Y = all.Y.topRows(split);
  r.train.input_names = all.input_names;
  r.train.output_names = all.output_names;
  r.train.output_units = all.output_units;
  r.valid = all;
  r.eval_from = r.table1_from = split;
  r.record_sample_time_s = tb.ts;
  r.decimation = tb.m;
  r.validation = {{"data", a.data},
                  {"holdout", a.holdout},
                  {"validation_from_s", split * dt},
                  {"samples_total", n},
                  {"record_samples", t.rows()},
                  {"record_sample_time_s", tb.ts},
                  {"record_sample_time_from", tb.source},
                  {"decimation", {{"factor", tb.m}, {"method", tb.m > 1 ? "block_mean" : "none"}}}};
  r.describe = "the last " + std::to_string(static_cast<int>(std::lround(100 * a.holdout))) + "% of " + a.data;
  return r;
}

}  // namespace elevsim
