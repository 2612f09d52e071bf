// The case's options check themselves in their own terms (the field, its
// value, its range and unit, as {field} marks), and the command layer's one
// table (apps/flag_names) turns each field into the flag the user typed: the
// terminal text is what it was when the libraries named the flags themselves.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "analysis/atomic_output.h"
#include "apps/flag_names.h"
#include "cases/case_options.h"
#include "cases/case_pipeline.h"
#include "cases/control_option_rows.h"
#include "cases/controller_preparation.h"
#include "common/input_error.h"
#include "common/number_text.h"
#include "controllers/tuning/ga_search.h"
#include "plugin/engine_model.h"
#include "plugin/identification_experiment.h"
#include "plugin/rail_profile.h"
#include "plugin/shaft_rails.h"
#include "plugin/trip_profile.h"
#include "tests/mujoco_fixture.h"

namespace elevsim {
namespace {

// an error's {field} text, its what() and the user's message
struct Said {
  std::string fields, what, user;
};

template <class F>
Said said(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return {e.field_text(), e.what(), user_message(e)};
  }
  return {"no error", "no error", "no error"};
}

TEST(OptionsValidate, LoadCaseNamesTheFieldAndTheUserReadsTheFlag) {
  EXPECT_NO_THROW(LoadCase{}.validate());
  LoadCase l;
  l.mass_kg = -3;
  Said s = said([&] { l.validate(); });
  EXPECT_EQ(s.fields, "{mass_kg} must be positive (kg)");
  EXPECT_EQ(s.what, "mass_kg must be positive (kg)");
  EXPECT_EQ(s.user, "--mass must be positive (kg)");
  l = {};
  l.mass_kg = std::nan("");
  EXPECT_EQ(said([&] { l.validate(); }).user, "--mass must be positive (kg)");
  l = {};
  l.inertia_kgm2 = -1;
  s = said([&] { l.validate(); });
  EXPECT_EQ(s.fields, "{inertia_kgm2} must be positive (kg m^2)");
  EXPECT_EQ(s.user, "--inertia must be positive (kg m^2)");
  l = {};
  l.force_limit_n = -5;
  s = said([&] { l.validate(); });
  EXPECT_EQ(s.fields, "{force_limit_n} must be within 1..1e+06 (N): a guide-shoe actuator's rating");
  EXPECT_EQ(s.user, "--force-limit must be within 1..1e+06 (N): a guide-shoe actuator's rating");
  l.force_limit_n = 1e-300;  // positive, yet no actuator: refused here, not in a later stage under another name
  EXPECT_EQ(said([&] { l.validate(); }).user,
            "--force-limit must be within 1..1e+06 (N): a guide-shoe actuator's rating");
  l = {};
  l.load = "medium";
  s = said([&] { l.validate(); });
  EXPECT_EQ(s.fields, "{load} medium: use light or heavy");
  EXPECT_EQ(s.user, "--load medium: use light or heavy");
  l.load = "heavy";
  l.mass_kg = 2500;  // 0 and positive values are the model's own or an override
  EXPECT_NO_THROW(l.validate());
}

ENGINE_TEST(EngineOptionsValidate, LoadingACarChecksItsLoadCaseFirst) {
  LoadCase l;
  l.force_limit_n = -1;
  EXPECT_EQ(said([&] { EngineModel::load("", l); }).user,
            "--force-limit must be within 1..1e+06 (N): a guide-shoe actuator's rating");
  l = {};
  l.mass_kg = -2;
  EXPECT_EQ(said([&] { EngineModel::load("", l); }).fields, "{mass_kg} must be positive (kg)");
}

TEST(OptionsValidate, RailOptionsNameTheFieldAndTheUserReadsTheFlag) {
  EXPECT_NO_THROW(RailOptions{}.validate());
  RailOptions r;
  r.speed_mps = 0;
  Said s = said([&] { r.validate(); });
  EXPECT_EQ(s.fields, "{speed_mps} must be positive (m/s)");
  EXPECT_EQ(s.what, "speed_mps must be positive (m/s)");
  EXPECT_EQ(s.user, "--speed must be positive (m/s)");
  // a trip sets its own speed
  r.trip = parse_trip_spec("height=50,speed=4,acceleration=1,jerk=1");
  EXPECT_NO_THROW(r.validate());
  // a map of the shaft is read along a trip
  ShaftContext c;
  c.height_m = 60;
  r = {};
  r.map = make_shaft_rails("psd", c);
  s = said([&] { r.validate(); });
  EXPECT_EQ(s.fields, "a rail map over the shaft's height needs a trip ({trip})");
  EXPECT_EQ(s.user, "a rail map over the shaft's height needs a trip (--trip)");
  EXPECT_EQ(said([&] { build_rail_map(r); }).user, s.user);
}

TEST(OptionsValidate, GaOptionsNameTheFieldTheValueAndTheRange) {
  EXPECT_NO_THROW(GaOptions{}.validate());
  GaOptions g;
  g.population = 1;
  Said s = said([&] { g.validate(); });
  EXPECT_EQ(s.fields, "{population} 1: must be at least 2");
  EXPECT_EQ(s.user, "population 1: must be at least 2");  // no flag sets it
  g = {};
  g.generations = -1;
  EXPECT_EQ(said([&] { g.validate(); }).fields, "{generations} -1: must be non-negative");
  g = {};
  g.log10_q_min = 3;
  EXPECT_EQ(said([&] { g.validate(); }).fields,
            "{log10_q_min} 3, {log10_q_max} 2: must be finite, the minimum at most the maximum");
  g = {};
  g.log10_r_max = INFINITY;
  EXPECT_EQ(said([&] { g.validate(); }).what,
            "log10_r_min -5, log10_r_max inf: must be finite, the minimum at most the maximum");
  // the search itself checks them
  g = {};
  g.population = 1;
  EXPECT_EQ(
      said([&] { ga_search([](const std::vector<double>&) { return 0.0; }, {0.0}, {1.0}, {0.5}, g, "test"); }).fields,
      "{population} 1: must be at least 2");
}

TEST(OptionsValidate, PreparationOptionsCheckTheirGaAndTheTrainingRecord) {
  const PreparationOptions defaults;
  EXPECT_NO_THROW(defaults.validate());
  PreparationOptions p;
  p.training_duration_s = 0;
  Said s = said([&] { p.validate(); });
  EXPECT_EQ(s.fields, "{training_duration_s} 0: must be positive (s)");
  EXPECT_EQ(s.user, "training_duration_s 0: must be positive (s)");
  p.training_duration_s = INFINITY;
  EXPECT_EQ(said([&] { p.validate(); }).fields, "{training_duration_s} inf: must be positive (s)");
  PreparationOptions q;
  q.ga.generations = -2;
  EXPECT_EQ(said([&] { q.validate(); }).fields, "{generations} -2: must be non-negative");
}

// messages of the libraries below the commands read as they did when they named the flags
TEST(FlagNames, LibraryMessagesReadAsTheFlags) {
  RailContext c;
  c.duration_s = 10;
  Said s = said([&] { make_rail("pink", c); });
  EXPECT_EQ(s.fields, "{spec}: unknown profile 'pink' (use white, psd, joints, csv:FILE or none)");
  EXPECT_EQ(s.user, "--rail: unknown profile 'pink' (use white, psd, joints, csv:FILE or none)");
  EXPECT_EQ(said([&] { make_rail("white:rms=x", c); }).user, "--rail white:rms=x: rms=x is not a number");
  c.speed_mps = -1;
  EXPECT_EQ(said([&] { make_rail("white", c); }).user, "--speed must be within 0..30, above 0 (m/s)");
  c.speed_mps = 1e308;
  EXPECT_EQ(said([&] { make_rail("white", c); }).user, "--speed must be within 0..30, above 0 (m/s)");
  c.speed_mps = 4;
  EXPECT_EQ(said([&] { make_rail("white+", c); }).user, "--rail white+: an empty term (a '+' with nothing beside it)");
  EXPECT_EQ(said([] { OutputFolder(""); }).user, "--out: the output name is empty");
  EXPECT_EQ(said([] { check_steady_window(1, 0.5); }).user,
            "--warmup 0.5 s and --duration 1 s leave a steady window of 0.5 s: the indicators need at least 1 s (the "
            "MTVV's running window)");
  EXPECT_EQ(said([] { parse_experiment("lab"); }).user,
            "--experiment: 'lab' is not an experiment (exact, parked, moving or installation)");
}

// each control option's range and names are its row's: validate() refuses a
// value outside the row's range in the row's words, the field-to-flag table
// reads the row's flag, and every choice's name round-trips through the field
TEST(ControlOptionRows, ValidateAndTheFlagsSpeakTheRowsRangesAndNames) {
  for (const ControlOptionRow& row : control_option_rows()) {
    EXPECT_EQ(flag_of_field(row.field), row.flag);
    ControlOptions o;
    if (row.number) {
      EXPECT_EQ(row.refusal(o.*row.number), "") << row.field << ": its default is allowed";
      const double out = std::isinf(row.hi) ? -1 : 2 * row.hi + 1;
      o.*row.number = out;
      EXPECT_EQ(said([&] { o.validate(); }).fields,
                "{" + row.field + "} " + number_text(out) + ": must be " + row.range_text());
      o.*row.number = row.lo;  // the bound itself: allowed unless the range is above it
      EXPECT_EQ(row.refusal(row.lo).empty(), !row.above_lo) << row.field;
    } else if (!row.text) {
      for (const std::string& name : row.choices) {
        row.choose(o, name);
        EXPECT_EQ(row.chosen(o), name);
      }
      EXPECT_EQ(row.refusal("maybe"), "use " + row.choice_list());
    }
  }
  EXPECT_EQ(control_option_row("delay_s").range_text(), "within 0..1 (s)");
  EXPECT_EQ(control_option_row("control_rate_hz").range_text(), "positive (Hz)");
  EXPECT_EQ(control_option_row("design_model").refusal("exact"), "use identified or analytic");
  EXPECT_EQ(said([] {
              ControlOptions o;
              o.delay_s = 2;
              o.validate();
            }).user,
            "--delay 2: must be within 0..1 (s)");
}

// text that is not a field (a file name, the user's own spec) keeps its braces
TEST(FlagNames, LiteralTextKeepsItsBraces) {
  EXPECT_EQ(InputError::literal("a{b}c"), "a{{b}}c");
  const InputError e = InputError::about_fields("{spec} " + InputError::literal("csv:r{1}.csv") + ": no such file");
  EXPECT_EQ(std::string(e.what()), "spec csv:r{1}.csv: no such file");
  EXPECT_EQ(user_message(e), "--rail csv:r{1}.csv: no such file");
  RailContext c;
  c.duration_s = 10;
  EXPECT_EQ(said([&] { make_rail("white:{x}=1", c); }).user,
            "--rail white:{x}=1: unknown key '{x}' for white (keys: fmax, fmin, rms)");
  // a plain message inside a {field} text
  const std::runtime_error plain("file {a}.json: bad");
  const InputError wrapped = InputError::about_fields("{controller} lqg: " + field_text_of(plain));
  EXPECT_EQ(user_message(wrapped), "--controller lqg: file {a}.json: bad");
  EXPECT_EQ(std::string(wrapped.what()), "controller lqg: file {a}.json: bad");
}

}  // namespace
}  // namespace elevsim
