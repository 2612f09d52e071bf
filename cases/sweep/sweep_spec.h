#pragma once
// A sweep file (TOML) and the cases it names. Every combination of the [grid]
// values is one case; cases are numbered in a fixed order (the order of the
// keys below, the last varying fastest), so a case's id does not depend on how
// or where it runs.
//
//   [sweep]                       # settings shared by every case
//   duration_s = 30               # simulated time per case (s)
//   warmup_s = 10                 # start of the record left out of the indicators (s)
//   [grid]                        # lists; a missing key takes the default in ()
//   load = ["light", "heavy"]     # (["light"])
//   mass_kg = [2500.0]            # overrides the load's mass (none)
//   speed_mps = [4.0]             # ([4.0])
//   rail = ["white"]              # --rail specifications (["white"])
//   seed = [1, 2]                 # rail and noise seeds ([1])
//   controller = ["passive"]      # (["passive"])
//   force_limit_n = [300.0]       # (the model's)
//   actuator_lag_s = [0.005]      # ([0.005])
//   noise = ["on"]                # sensor noise on/off (["on"])
//   noise_scale = [1.0]           # the sensor noise densities times this ([1.0])
//   duration_s = [30.0]           # per-case simulated time (s) ([sweep] duration_s)
//   adapt = ["off"]               # im-smc's online load estimate, on/off (["off"]); other
//                                 # controllers get the "off" cases only
//   experiment = ["installation"] # im-smc's identification: installation (the commissioning
//                                 # through the sensors, the default) or one of the paper's
//                                 # experiments exact, parked, moving (--commissioning paper);
//                                 # other controllers get "installation" only
//   design_model = ["identified"] # what lqg, ga-lqr (and ga-smc's GA) are designed on:
//                                 # identified or analytic (["identified"]); other
//                                 # controllers get the "identified" cases only
//
// Whole trips: `trip = "height=H,speed=V,acceleration=A,jerk=J[,...]"` in
// [sweep] (the --trip grammar) makes every case that trip, its record the
// trip's and its indicators from the motion's start (no duration_s, warmup_s
// or speed_mps then). The grid may vary its fields (the [sweep] trip's value
// when missing):
//   trip_height_m = [400.0]  trip_speed_mps = [6.0, 10.0]
//   trip_acceleration_mps2 = [0.8, 1.0]  trip_jerk_mps3 = [1.0, 1.5]
// The rail of a trip is the shaft's map (default the trips' shaft, not white).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cases/case_pipeline.h"
#include "plugin/trip_profile.h"

namespace elevsim {

// one case of the grid: a case as every command describes one, with its
// values as results.csv's parameter columns write them
struct SweepCase {
  long id = 0;
  CaseDescription description;          // the car (load, mass, force limit), controller, rail, control, record
  std::vector<std::string> parameters;  // in sweep_parameter_columns()'s order, "case" first
};

struct SweepSpec {
  double duration_s = 30, warmup_s = kDefaultWarmup_s;  // defaults of the cases; warmup for all
  std::optional<TripSpec> trip;                         // [sweep] trip: every case a trip
  std::vector<SweepCase> cases;
};

// the longest case a sweep takes (s)
inline constexpr double kMaxSweepDuration_s = 1e5;

// at most this many combinations of the [grid] lists (the cases are held in memory)
inline constexpr double kMaxSweepCases = 1e6;

// throws InputError naming the file, the key and its line
SweepSpec read_sweep(const std::string& file);

// the parameter columns of results.csv (SweepCase::parameters)
const std::vector<std::string>& sweep_parameter_columns();

}  // namespace elevsim
