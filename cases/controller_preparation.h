#pragma once
// What a controller needs before it can run, done the way the paper does it:
//   ga-lqr: LQR weights tuned by the GA on a training rail record (seed + 1000),
//           or loaded from a weights file;
//   im-smc: a model identified on the car first (the identification
//           experiment, seed + 2000), or loaded from an identified_model.json;
//   ga-smc: that model, and IM-SMC's parameters tuned by the GA with GA-LQR's
//           budget on GA-LQR's training rail (seed + 1000), or loaded from a
//           ga_smc_parameters.json;
//   ga-skyhook: skyhook's gains tuned by the GA with GA-LQR's budget on
//           GA-LQR's training rail (seed + 1000), or loaded from a
//           ga_skyhook_gains.json.
// On the identified design basis (--design-model identified, the default) lqg
// and ga-lqr take IM-SMC's identified model too (the same experiment and seed),
// and the GA tunes ga-lqr and ga-smc in closed loop with that model
// (controllers/model/design_basis.h); on the analytic basis, with the analytic car.
// The training and identification seeds are never the evaluation seed.

#include <Eigen/Dense>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/atomic_output.h"
#include "cases/case_options.h"
#include "cases/progress.h"
#include "controllers/tuning/ga_lqr_tuning.h"
#include "plugin/identification_experiment.h"

namespace elevsim {

// the preparation's seeds: the rail seed plus these
constexpr uint64_t kTrainingSeedOffset = 1000;        // GA-LQR's training rail
constexpr uint64_t kIdentificationSeedOffset = 2000;  // IM-SMC's identification experiment

// IM-SMC's identification experiment: the gap sensors a car with active guides
// carries, 2 ms samples (5 ms block means blur the roller band the law acts
// in, docs/control.md); its seed comes from the rail's
ExperimentOptions im_smc_identification_experiment();

// the GA's budget (GaOptions' defaults) on the machine's hardware threads: a
// tuning's result does not depend on its threads
GaOptions training_ga_defaults();

struct PreparationOptions {
  std::string identified_file;  // an identified_model.json for IM-SMC, and lqg, ga-lqr on the identified basis
                                // (empty: identify the car first)
  // by TunedPart::key ("weights", "smc_parameters", "skyhook_gains"): the file
  // a tuned part is read from instead of tuned (absent or empty: tune it first)
  std::map<std::string, std::string> tuned_files;
  GaOptions ga = training_ga_defaults();  // its seed is the rail's
  double training_duration_s = 20;        // GA training record (s)
  ExperimentOptions identification = im_smc_identification_experiment();
  // an identification without the rail (parked, installation): fit the
  // drawing's mass, inertia, springs and dampers to the identified actuator
  // path before its completion (controllers/identification/datasheet_fit.h),
  // as a population's car is commissioned; off: the drawing as it is
  bool fit_datasheet = false;

  // throws an InputError naming the field, its value and its unit: ga's
  // (GaOptions::validate) and {training_duration_s} positive (s); checked
  // before a GA tuning (identification's options are checked by the experiment)
  void validate() const;
  // tuned_files' file for the part, or empty
  std::string tuned_file(const TunedPart& part) const;
};

struct PreparedController {
  ControllerSetup setup;
  // what was done (tuned weights, identification fit), for the results JSON; empty: nothing
  nlohmann::json report;
  // what a user should read before trusting a result on this setup (an
  // identified model that failed its acceptance check), one sentence each
  std::vector<std::string> notes;
};

// The acceptance check of every identification a law is designed on, as a
// commissioning engineer makes it: the identified model, driven by the inputs
// of a second experiment on its own seed (the identification's + 1,
// kAcceptanceRun_s long), against that run's recorded acceleration output
// (a_com_sensor, or a_com in the paper's setting), after its first second:
// a free-run fit (100 (1 - |y - y_model| / |y - mean y|), %) below
// kAcceptanceFit_percent fails it. A failed check is a note, not an error.
inline constexpr double kAcceptanceRun_s = 20;
inline constexpr double kAcceptanceFit_percent = 80;
// an installation's model that fails the check is identified again from a
// record this many times as long, up to this many records in all (60, 240
// and 960 s: 16 minutes at the landing), and the best-fitting one is kept
inline constexpr double kCommissioningRecordGrowth = 4;
inline constexpr int kCommissioningAttempts = 3;

PreparedController prepare_controller(const std::string& name, const EngineModel& engine, const ControlOptions& control,
                                      const RailOptions& rail, const PreparationOptions& prep,
                                      const ProgressReports& progress = {});

// prepare_controller for several controllers on one car: every controller that
// needs the car identified (im-smc, im-smc-map, ga-smc, and lqg, ga-lqr on the
// identified basis) shares one identification (and its report)
class SharedPreparation {
 public:
  PreparedController prepare(const std::string& name, const EngineModel& engine, const ControlOptions& control,
                             const RailOptions& rail, const PreparationOptions& prep,
                             const ProgressReports& progress = {});

 private:
  std::optional<PreparedController> identified_;
};

// A car of a population commissioned (elevsim benchmark --population): the
// factory's preparation of the law (on the nominal car, its tuned parts GA-tuned
// there once, as a maker ships them) with the model identified on `physical`,
// the car itself, through the run's sensor set on `rail`'s identification seed
// (rail.seed + kIdentificationSeedOffset), and checked on it. What the designs
// read of the car's numbers (mass, inertia, the analytic structure that
// completes an unmeasured rail's columns) is `datasheet`'s, the nominal car's
// drawing (an installation knows its car's drawing, not the car as built), or
// with prep.fit_datasheet that drawing fitted to the car's identification. A
// law that needs no identified model is the factory's. Every law of one car
// shares one identification.
class CarCommissioning {
 public:
  PreparedController commission(const std::string& name, const PreparedController& factory,
                                const EngineModel& datasheet, const EngineModel& physical,
                                const ControlOptions& control, const RailOptions& rail, const PreparationOptions& prep,
                                const ProgressReports& progress = {});

 private:
  std::optional<PreparedController> identified_;
};

// the training record the GA's closed loop is driven by: the rail at the
// rollers, one row per control period dt, [x_r1..4 (m), v_r1..4 (m/s)]; the
// preparation plays it on the rail seed + kTrainingSeedOffset
Eigen::MatrixXd training_rail(const RailOptions& rail, const EngineModel& engine, double duration_s, double dt);

// a preparation file that none of `names` reads is refused before any work
// (an InputError naming the field and the controllers that read it): the
// identified model for the controllers that identify the car on this design
// basis, a tuned part's file for the controllers with that part
void check_preparation_files(const std::vector<std::string>& names, const ControlOptions& control,
                             const PreparationOptions& prep, const std::string& flag);

// the files a run writes into `out` so that the next one can read them
// instead of preparing again: the identified model when the controller
// identified the car, its tuned part when the GA tuned it; `load` names the car
// in the identified model
void write_prepared_files(OutputFolder& out, const std::string& name, const ControlOptions& control,
                          const PreparationOptions& prep, const PreparedController& prepared, const std::string& load);

// a SimulationError (exit 3) for a law whose loop on its own design model is
// unstable (Controller::design_loop_spectral_radius above 1 + kMarginalRadius),
// naming it; a mode on the unit circle to rounding (an integrator) passes
inline constexpr double kMarginalRadius = 1e-9;
void refuse_unstable_design_loop(const Controller& c);

// make_controller with the errors of a bad setup (an identified model it cannot
// use, weights that do not stabilise) as InputError naming the file; a law
// unstable on its own design model refused (refuse_unstable_design_loop)
std::unique_ptr<Controller> build_controller(const std::string& name, const EngineModel& engine,
                                             const ControllerSetup& setup, const PreparationOptions& prep);

}  // namespace elevsim
