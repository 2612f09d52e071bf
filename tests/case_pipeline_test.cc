// The case pipeline (cases/case_pipeline.h): one call gives the record the
// engine gives directly, with the indicators, the preparation's report and the
// controller's diagnostics.
#include "cases/case_pipeline.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/input_error.h"
#include "tests/mujoco_fixture.h"

namespace elevsim {
namespace {

CaseDescription short_passive_case() {
  CaseDescription c;
  c.controller = "passive";
  c.rail.seed = 3;
  c.duration_s = 2;
  c.warmup_s = 1;
  return c;
}

// watches a controller and records the time of its last tick as a diagnostic
class TickClock final : public Controller {
 public:
  explicit TickClock(std::unique_ptr<Controller> inner) : inner_(std::move(inner)) {}
  std::string name() const override { return inner_->name(); }
  std::string sensors_used() const override { return inner_->sensors_used(); }
  void reset() override { inner_->reset(); }
  void compute(const Measurement& y, Forces& u) override {
    inner_->compute(y, u);
    last_tick_s_ = y.t;
    ++ticks_;
  }
  std::vector<DiagnosticColumn> diagnostic_columns() const override {
    return {{"last_tick_s", [this] { return last_tick_s_; }}};
  }
  std::string diagnostics_key() const override { return "clock"; }
  std::vector<DiagnosticValue> diagnostic_values() const override { return {{"ticks", double(ticks_)}}; }

 private:
  std::unique_ptr<Controller> inner_;
  double last_tick_s_ = 0;
  long ticks_ = 0;
};

ENGINE_TEST(CasePipeline, GivesTheRecordTheEngineGivesDirectly) {
  const EngineModel engine = EngineModel::load("");
  const CaseDescription c = short_passive_case();
  const CaseResult r = run_case(engine, c);

  auto controller = make_controller("passive", engine.parameters(), controller_setup(c.control));
  const auto rail = build_rail(c.rail, engine, c.duration_s);
  SimulationOptions so;
  so.duration_s = c.duration_s;
  so.host = host_options(c.control, c.rail.seed);
  const Table direct = simulate_engine(engine, controller.get(), *rail, so);

  EXPECT_EQ(r.timeseries.names, direct.names);
  EXPECT_EQ(r.timeseries.column("a_com"), direct.column("a_com"));
  EXPECT_EQ(r.controller, "passive");
  EXPECT_EQ(r.rail, rail->describe());
  EXPECT_TRUE(r.indicators.contains("acceleration"));
  EXPECT_TRUE(r.actuator.contains("power_w"));
  EXPECT_TRUE(r.prepared.report.empty());  // passive needs no preparation
  EXPECT_TRUE(r.diagnostics.empty());
}

ENGINE_TEST(CasePipeline, RecordsTheDiagnosticsOfAWatchingController) {
  const EngineModel engine = EngineModel::load("");
  CaseHooks hooks;
  hooks.watch = [](std::unique_ptr<Controller> law) { return std::make_unique<TickClock>(std::move(law)); };
  const CaseResult r = run_case(engine, short_passive_case(), hooks);
  ASSERT_TRUE(r.timeseries.has("last_tick_s"));
  EXPECT_NEAR(r.timeseries.column("last_tick_s").back(), 2.0, 2e-3);
  ASSERT_TRUE(r.diagnostics.contains("clock"));
  EXPECT_NEAR(r.diagnostics["clock"]["ticks"].get<double>(), 2000, 2);  // 1 kHz for 2 s
}

ENGINE_TEST(CasePipeline, ThePreparationGetsTheLongStagesReported) {
  const EngineModel engine = EngineModel::load("");
  CaseDescription c = short_passive_case();
  std::vector<std::string> labels;
  CaseHooks hooks;
  hooks.progress = [&](const std::string& label) {
    labels.push_back(label);
    return ProgressReport([](double) {});
  };
  hooks.simulation_label = "simulating";
  run_case(engine, c, hooks);
  EXPECT_EQ(labels, (std::vector<std::string>{"simulating"}));  // passive: no preparation
}

}  // namespace
}  // namespace elevsim

namespace elevsim {
namespace {

// ControlOptions check themselves in their own terms: the field, the value, the
// range and its unit; the {field} marks are left for the command layer
TEST(ControlOptionsValidate, NamesTheFieldTheValueAndTheUnit) {
  EXPECT_NO_THROW(ControlOptions{}.validate());
  auto message = [](ControlOptions o) {
    try {
      o.validate();
    } catch (const InputError& e) {
      EXPECT_EQ(InputError::plain(e.field_text()), e.what());
      return e.field_text();
    }
    return std::string("no error");
  };
  ControlOptions o;
  o.noise_scale = -1;
  EXPECT_EQ(message(o), "{noise_scale} -1: must be within 0..1000, above 0");
  o.noise_scale = 1e308;  // finite and positive, yet no sensor set: refused, not a silent passive run
  EXPECT_EQ(message(o), "{noise_scale} 1e+308: must be within 0..1000, above 0");
  o = {};
  o.actuator_lag_s = -0.005;
  EXPECT_EQ(message(o), "{actuator_lag_s} -0.005: must be within 0..1 (s)");
  o.actuator_lag_s = 1e308;
  EXPECT_EQ(message(o), "{actuator_lag_s} 1e+308: must be within 0..1 (s)");
  o = {};
  o.delay_s = 1e4;
  EXPECT_EQ(message(o), "{delay_s} 10000: must be within 0..1 (s)");
  o = {};
  o.rail_map_shift_s = 0.2;
  EXPECT_EQ(message(o), "{rail_map_shift_s} 0.2: must be within -0.1..0.1 (s)");
  o = {};
  o.law_options["adapt"] = "maybe";
  EXPECT_EQ(message(o), "{adapt} maybe: use on or off");
  // the host's options are checked the same way
  o = {};
  o.noise_scale = std::nan("");
  EXPECT_THROW(host_options(o, 1), InputError);
}

}  // namespace
}  // namespace elevsim
