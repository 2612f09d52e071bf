#pragma once
// The controllers elevsim knows by name: the only list of them. Each entry says
// what the controller is, what it needs before it can be built (tuned LQR
// weights, an identified model), what it takes (a rail map, adaptation) and how
// to build it. Commands read these properties; they never compare names.
// A part the GA tunes (weights, parameters, gains) is a TunedPart the entry
// points at (controllers/tuning/tuned_part.h): its file, flag and report keys with it.
// Each kind describes itself in its family's file (controllers/kinds/); the
// registry is their list, one line a kind (the model: MJPC's planner and task
// lists); docs/architecture.md has the recipe.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controllers/controller.h"
#include "controllers/identification/hankel_toeplitz_model.h"
#include "controllers/instrumentation.h"
#include "controllers/law_option.h"
#include "controllers/law_parameters.h"
#include "controllers/laws/lqg_controller.h"  // NoiseModel
#include "controllers/model/control_design_model.h"
#include "controllers/tuning/tuned_part.h"

namespace elevsim {

// how the identified model was recorded, and the car it describes: what every
// law that reads the model (IM-SMC; lqg, ga-lqr on the identified basis) needs
// with it. Filled where the model is made or read (cases/controller_preparation,
// cases/controller_files)
struct IdentifiedReading {
  bool block_mean_outputs = true;         // the model's outputs are block means (elevsim identify)
  double block_mean_subsample_s = 0.001;  // the period of the samples each block mean averages (s)
  double car_mass_kg = 0;                 // m0: the car the model describes (kg); 0: not known
  double car_inertia_kgm2 = 0;            // I0 (kg m^2)
};

// what a law needs of its identified model, set by the kind's options (--adapt
// on), held in ControllerSetup::hand: the model's order (0: from the singular
// values), and the model car's mass and inertia; `asked_by` names the option
// for the messages ("{adapt} on")
struct IdentifiedNeeds {
  int order = 0;
  bool car_numbers = false;
  std::string asked_by;
};

// what a controller is built from; the preparation (tuning, identification)
// that fills it is done before, by the caller. It holds what every kind shares;
// a kind's own values are in `hand` and `tuned`, by their type
struct ControllerSetup {
  double control_period_s = 1e-3;
  double actuator_lag_s = kDefaultActuatorLag_s;  // the actuator lag the design models assume (s)
  NoiseModel noise;
  std::optional<DiscreteStateSpace> identified;  // the identified model (inputs u1..4, xr1..4)
  std::vector<std::string> identified_outputs;
  IdentifiedReading identified_reading;
  uint64_t seed = 1;  // excitations: their seed
  // each kind's hand values, one per type: LqrWeights (lqg, hinf's start, the
  // oracle), ImSmcOptions (the sliding-mode laws; --smc, --adapt), SkyhookOptions
  LawParameters hand;
  // each tuned part's values (controllers/tuning/tuned_part.h): what the GA
  // found, or its file gives; the kind that needs them refuses a setup without
  LawParameters tuned;
  // what lqg and ga-lqr are designed on, and what the GA's training loop
  // simulates (--design-model): Identified takes `identified` (the model
  // IM-SMC is designed on); a setup without one is on the analytic model
  DesignBasis design_basis = DesignBasis::Analytic;
  // the law's effort knob (ControllerEntry::effort_knob) scaled by this: above
  // 1 the law pushes harder, below 1 softer; 1: the law as designed or tuned
  double effort_scale = 1;
};

struct ControllerEntry {
  std::string name;
  std::string help;                     // one line: what it is
  bool baseline = false;                // the passive car the reductions are taken against
  bool reference_only = false;          // reads the engine's true state: a labelled reference
  bool ablation = false;                // a law with a part switched off: what that part adds, not a law to run
  bool excitation = false;              // open-loop actuator excitation, for identification records
  bool needs_identified_model = false;  // a model identified on the car (or an identified_model.json)
  const TunedPart* tuned = nullptr;     // a part the GA tunes first (or its file gives); null: none
  bool uses_design_basis = false;       // designed (lqg, ga-lqr) or GA-tuned (ga-smc) on ControllerSetup::design_basis
  bool uses_rail_map = false;           // takes the rail at the rollers from a rail map
  // the options it takes from the command line (--smc, --adapt), declared by its kind
  std::vector<const LawOption*> options;
  bool paper_method = false;  // the paper's own law: the benchmark's paired differences are against it
  bool in_benchmark = false;  // in benchmark's default --controllers
  bool in_compare = false;    // in compare's default --controllers
  // what ControllerSetup::effort_scale k scales ("the control weight r / k^2");
  // empty: the law has no effort knob (passive, the excitations)
  std::string effort_knob;
  // its colour in every figure ("#rrggbb"): one per law, told apart with the
  // common colour-vision deficiencies (Okabe and Ito's palette, then Tol's)
  std::string colour = "#000000";
  // throws std::invalid_argument for a setup it cannot use
  std::function<std::unique_ptr<Controller>(const CarParameters&, const ControllerSetup&)> make;
};

// every controller, in the order help texts list them
const std::vector<ControllerEntry>& controller_entries();
// throws std::invalid_argument naming the known controllers for an unknown name
const ControllerEntry& controller_entry(const std::string& name);
bool is_controller(const std::string& name);
std::vector<std::string> controller_names();
// the names whose entry has the property, e.g. controllers_where(&ControllerEntry::uses_rail_map)
std::vector<std::string> controllers_where(bool ControllerEntry::*property);
// the entry has an effort knob (a non-empty effort_knob)
bool has_effort_knob(const ControllerEntry& e);
// the entry needs a model identified on the car: its own (IM-SMC), or its
// design basis's (lqg, ga-lqr on DesignBasis::Identified)
bool needs_identified_model(const ControllerEntry& e, DesignBasis basis);
// needs_identified_model, or a tuned part: work (or a file) before the run
bool needs_preparation(const ControllerEntry& e, DesignBasis basis);
// every entry's tuned part, once each, in the entries' order
std::vector<const TunedPart*> tuned_parts();
// every entry's options, once each, in the entries' order
std::vector<const LawOption*> law_options();
// the entry takes the option `key` ("adapt")
bool takes_option(const ControllerEntry& e, const std::string& key);
// the names of the entries that take the option `key`
std::vector<std::string> controllers_taking(const std::string& key);
// the names whose entry has the property, comma-separated (a default list of a command)
std::string controller_list_where(bool ControllerEntry::*property);
// the one entry with the property (paper_method, baseline); throws std::logic_error unless exactly one has it
const ControllerEntry& the_controller_where(bool ControllerEntry::*property);
// the entries' help lines, aligned
std::string controller_help();
// the colour of a figure's row: its controller's, for a row named after one
// (NAME, NAME@nominal, NAME@effort=K); empty otherwise (the figure's palette)
std::string row_colour(const std::string& row);
// controller_entry(name).make(p, setup)
std::unique_ptr<Controller> make_controller(const std::string& name, const CarParameters& p,
                                            const ControllerSetup& setup = {});

}  // namespace elevsim
