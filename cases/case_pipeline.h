#pragma once
// One case: one controller on one car under one rail, and what it gives.
//   prepare (cases/controller_preparation) -> build the controller (the
//   registry) -> build the rail -> simulate on the engine (plugin/) -> metrics
//   (analysis/).
// The commands describe their cases, call run_case and print; a command that
// shares a stage (one preparation for many seeds, one car for many cases)
// calls the stages it does not share.

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/csv_table.h"
#include "analysis/vibration_metrics.h"
#include "cases/case_options.h"
#include "cases/controller_preparation.h"
#include "cases/progress.h"
#include "plugin/engine_simulation.h"

namespace elevsim {

// {warmup_s} non-negative and below {duration_s}, and the steady window
// between them at least the longest window of the indicators (the MTVV's 1 s,
// analysis/ride_quality.h); an InputError naming both fields
void check_steady_window(double duration_s, double warmup_s);

struct CaseDescription {
  CarOptions car;                      // the car and its load case
  std::string controller = "passive";  // a controller of the registry
  ControlOptions control;              // the host (rate, sensors, noise, delay, lag) and the designs' assumptions
  RailOptions rail;                    // its seed is also the sensor noise's and the preparation's base seed
  PreparationOptions preparation;
  // with rail.trip, these two follow the trip (set_trip): the record is the
  // trip's duration and the indicators start with its motion
  double duration_s = 30;              // simulated time (s)
  double warmup_s = kDefaultWarmup_s;  // start of the record left out of the indicators (s)
  double sample_rate_hz = 1000;        // recording rate of the timeseries (Hz)
  double rail_margin_s = 0;            // the rail is generated this much beyond the run (s)
  LoadChange load_change;              // the car's load changing during the run (none by default)
  bool with_metrics = true;            // false: the record only (a video needs no indicators)

  // throws an InputError naming the field: a finite positive {duration_s}, its
  // steady window (check_steady_window) when the indicators are computed, and
  // {delay_s} shorter than the record; the options' own validate()s
  void validate() const;
};

struct CaseResult {
  std::string controller;       // the name the controller gives itself
  std::string sensors_used;     // what its law reads
  bool reference_only = false;  // it read the engine's true state (the oracle)
  std::string rail;             // the rail's description
  PreparedController prepared;  // the setup it was built from, and what the preparation did
  Table timeseries;             // the engine's columns (SI), then the controller's diagnostic columns
  nlohmann::json indicators;    // vibration_metrics over [warmup_s, duration_s]
  nlohmann::json actuator;      // actuator_metrics (force, power) over the same window
  nlohmann::json diagnostics = nlohmann::json::object();  // the controller's values, {key: {name: value}}
  std::vector<std::string> engine_warnings;               // MuJoCo's warnings that did not stop the run
  double simulation_wall_s = 0;                           // the engine's simulation alone (s of wall time)
  double simulation_cpu_s = 0;                            // and the process's CPU time over it (s)
  // the controller as the run left it (the outermost one when watched)
  std::unique_ptr<Controller> final_controller;
};

// what a caller adds to a case without changing it
struct CaseHooks {
  ProgressReports progress;      // reports of the long stages; empty: none
  std::string simulation_label;  // the simulation's progress label; empty: no report
  // wraps the built controller in one that watches it (an online identification,
  // a saturation count); the wrapper is what the engine runs
  std::function<std::unique_ptr<Controller>(std::unique_ptr<Controller>)> watch;
  // called when the controller and the rail are built, before the simulation
  std::function<void(const Controller&, const RailExcitation&)> before_simulation;
};

// a trip's record gets the car's height z (m), speed v_z (m/s) and
// acceleration a_z (m/s^2) along the shaft, at each of its times t
void add_trip_columns(Table& ts, const TripProfile& trip);

// a whole trip for c: c.rail.trip, and the duration and warm-up of its record
// (the trip's duration_s, the motion's start)
void set_trip(CaseDescription& c, const TripSpec& trip);
// the record's duration and the indicators' start: the trip's when c has one
double record_duration_s(const CaseDescription& c);
double indicator_start_s(const CaseDescription& c);

// the whole pipeline on c.car
CaseResult run_case(const CaseDescription& c, const CaseHooks& hooks = {});
// on a car loaded already (c.car's); im-smc and im-smc-map share one
// identification through `shared` when given
CaseResult run_case(const EngineModel& engine, const CaseDescription& c, const CaseHooks& hooks = {},
                    SharedPreparation* shared = nullptr);
// build -> rail -> simulate -> metrics for a controller prepared already on
// `design` (c.preparation is then only used to name its files in errors);
// simulated on `plant`, the same car or a perturbed copy of it; the rail
// comes from the design car. Throws SimulationError when the engine stops.
CaseResult run_prepared_case(const EngineModel& plant, const EngineModel& design, const CaseDescription& c,
                             const PreparedController& prepared, const CaseHooks& hooks = {});

// the description of the rail a case runs on (what CaseResult::rail will say)
std::string describe_case_rail(const EngineModel& engine, const CaseDescription& c);

}  // namespace elevsim
