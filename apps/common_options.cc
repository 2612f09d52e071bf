#include "apps/common_options.h"

#include "apps/flag_checks.h"
#include "apps/flag_names.h"
#include "cases/control_option_rows.h"
#include "common/input_error.h"
#include "common/range_text.h"
#include "plugin/identification_experiment.h"

namespace elevsim {

const char* const kRailHelp =
    "rail excitation, terms summed with '+':\n"
    "  white[:rms=M,fmin=HZ,fmax=HZ]   band-limited Gaussian white noise at each roller (default\n"
    "                                  rms 1.9e-4 m, 0.5-30 Hz; calibrated to the paper's Table 3)\n"
    "  psd[:rms=M,lmin=M,lmax=M,slope=W]  spatial random profile per rail, PSD ~ n^-W between\n"
    "                                  wavelengths lmin..lmax (default 1e-4 m, 0.2-20 m, 2),\n"
    "                                  swept at --speed: bottom rollers follow the top ones\n"
    "  joints[:length=M,step=M,kink=RAD,blend=M,kink_mean=RAD]  rail joints (default 5 m, 2e-4 m, 2e-4 rad,\n"
    "                                  0.02 m); kinks kink_mean +- kink (default 0: random signs alone)\n"
    "  csv:FILE                        measured profile, columns height, left, right (m)\n"
    "  none                            straight rails";

void add_car_options(CLI::App& app, CarOptions& o) {
  app.add_option("--load", o.load.load,
                 "load case: light (Table 2: m_c 2000 kg, I_c 4048 kg m^2) or heavy "
                 "(+1000 kg rated load: 3000 kg, 6072 kg m^2)")
      ->check(CLI::IsMember({"light", "heavy"}))
      ->capture_default_str();
  app.add_option("--mass", o.load.mass_kg,
                 "override the car mass m_c (kg); the inertia scales with it unless "
                 "--inertia is given")
      ->check(positive("kg"));
  app.add_option("--inertia", o.load.inertia_kgm2, "override the car tilt inertia I_c (kg m^2)")
      ->check(positive("kg m^2"));
  app.add_option("--force-limit", o.load.force_limit_n,
                 "force limit of each guide-shoe actuator (N; default: the "
                 "model's forcerange, 300 N)")
      ->check(within(kMinForceLimit_n, kMaxForceLimit_n, "N"));
  app.add_option("--mjcf", o.mjcf,
                 "MJCF file of a car with the structure of models/car.xml (default: the "
                 "built-in car)");
}

void add_rail_options(CLI::App& app, RailOptions& o) {
  app.add_option("--rail", o.spec, kRailHelp)->capture_default_str();
  app.add_option("--seed", o.seed, "random seed of the rail profile, a non-negative integer (same seed, same result)")
      ->check(seed_value())
      ->capture_default_str();
  app.add_option("--speed", o.speed_mps, "car speed along the rails (m/s, at most 30)")
      ->check(allowed_values([](double v) { return v > 0 && v <= kMaxCarSpeed_mps; },
                             range_text(0, kMaxCarSpeed_mps, true, "m/s")))  // as make_rail's
      ->capture_default_str();
}

void add_trip_option(CLI::App& app, std::string& text) {
  app.add_option("--trip", text,
                 std::string(kTripSpecHelp) + "; the rails are then the shaft's map over height (--rail, default " +
                     kDefaultShaftRail +
                     "), the record lasts the trip (no --duration, --warmup or "
                     "--speed), the indicators start with the motion, and timeseries.csv gains z (m), "
                     "v_z (m/s) and a_z (m/s^2)");
}

void apply_trip_option(const CLI::App& app, const std::string& text, CaseDescription& c) {
  if (app.count("--trip") == 0) return;
  for (const char* flag : {"--duration", "--warmup", "--speed"})
    if (app.get_option_no_throw(flag) && app.count(flag) > 0)
      throw InputError(std::string(flag) +
                       " does not combine with --trip: the trip sets the record's length, the "
                       "indicators' start (the motion's) and the speed");
  set_trip(c, parse_trip_flag(text));
  if (app.count("--rail") == 0) c.rail.spec = kDefaultShaftRail;
}

void add_output_options(CLI::App& app, std::string& out, bool& overwrite) {
  app.add_option("--out", out, "output folder")->capture_default_str();
  app.add_flag("--overwrite", overwrite, "replace the output if it exists (only a results folder of elevsim)");
}

void add_preparation_file_options(CLI::App& app, PreparationOptions& prep, const std::string& identified_scope,
                                  const std::string& tuned_scope) {
  app.add_option("--identified", prep.identified_file,
                 "im-smc and the controllers on --design-model identified: identified_model.json written by elevsim "
                 "identify or run" +
                     identified_scope + " (default: identify the car first)")
      ->check(CLI::ExistingFile);
  for (const TunedPart* part : tuned_parts())
    app.add_option(part->flag, prep.tuned_files[part->key],
                   part->file_help + ", written by elevsim run" + tuned_scope + " (default: the GA tunes it first)")
        ->check(CLI::ExistingFile);
}

namespace {

// a row's flag (cases/control_option_rows.h): a number checked against the
// row's range, a choice against its names, a name against its own table
void add_control_flag(CLI::App& app, ControlOptions& o, const ControlOptionRow& row) {
  if (row.number) {
    app.add_option(row.flag, o.*row.number, row.help)
        ->check(allowed_values([&row](double v) { return row.refusal(v).empty(); }, row.range_text()))
        ->capture_default_str();
    return;
  }
  if (row.text) {
    app.add_option(row.flag, o.*row.text, row.help)
        ->check(CLI::Validator(
            [&row](std::string& v) {
              try {
                row.check_text(v);
                return std::string();
              } catch (const InputError& e) {
                return user_message(e);
              }
            },
            row.check_word, row.field))
        ->capture_default_str();
    return;
  }
  app.add_option(
         row.flag,
         [&o, &row](const CLI::results_t& r) {
           row.choose(o, r.front());
           return true;
         },
         row.help)
      ->type_name("TEXT")
      ->check(CLI::IsMember(row.choices))
      ->default_str(row.chosen(o));
}

}  // namespace

void add_control_options(CLI::App& app, ControlOptions& o) {
  for (const ControlOptionRow& row : control_option_rows())  // the host's sensors
    if (row.group == ControlOptionRow::Group::Sensors) add_control_flag(app, o, row);
  for (const LawOption* opt : law_options()) {  // each kind's own (controllers/kinds/)
    std::string& value = o.law_options.emplace(opt->key, opt->fallback).first->second;
    CLI::Option* flag = app.add_option(opt->flag, value, opt->help);
    if (!opt->choices.empty()) flag->check(CLI::IsMember(opt->choices))->capture_default_str();
  }
  for (const ControlOptionRow& row : control_option_rows())  // what the laws are designed on
    if (row.group == ControlOptionRow::Group::Design) add_control_flag(app, o, row);
}

}  // namespace elevsim
