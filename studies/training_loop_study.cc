// How well the GA's training loop (controllers/tuning/training_loop) judges each law,
// against the engine on the same rail record: the hand passive, lqg and im-smc
// laws, each prepared as the benchmark prepares it (one identification per car),
// costed in the loop closed around the identified model (the identified design
// basis) and around the analytic car, and simulated on the engine.
//   elevsim_training_loop_study LOAD SEEDS SENSORS [COMMISSIONING]
//   elevsim_training_loop_study light 1-4 typical
//   elevsim_training_loop_study light 1-4 typical installation
// COMMISSIONING: paper (the default), installation (--commissioning), or parked or
// moving (--commissioning paper --experiment E)
// prints, per seed and law: the engine's RMS x_c'' (m/s^2) over 2-20 s of the
// training rail (seed + 1000) and each loop's cost over the engine's; and per
// seed, the zeros of IM-SMC's sliding channel on its model and on the car, and
// the identified model in the analytic car's coordinates: the relative
// error of its dynamics A, of its output rows C, of its force columns B_u and
// of its rail columns B_x (against the analytic car's x_r input with its rate,
// B_x + A B_v, the rail's effect on a model that takes x_r alone), and of the
// forces' feedthrough into a_com and theta_ddot (D_u).
#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "cases/case_pipeline.h"
#include "controllers/identification/model_resampling.h"
#include "controllers/identification/realisation_coordinates.h"
#include "controllers/kinds/kind_parts.h"
#include "controllers/laws/im_smc_controller.h"
#include "controllers/model/design_basis.h"
#include "controllers/model/transmission_zeros.h"
#include "controllers/tuning/training_loop.h"
#include "tests/analytic_identified.h"

namespace {

int usage(const std::string& why) {
  std::cerr << "elevsim_training_loop_study: " << why
            << "\nusage: elevsim_training_loop_study LOAD SEEDS SENSORS [COMMISSIONING]   (light|heavy, FIRST-LAST, a "
               "sensor set, paper|installation|parked|moving)\n";
  return 2;
}

// the identified model against the analytic car in the car's coordinates
// (controllers/identification/realisation_coordinates.h), from the outputs without
// feedthrough both have: x_c, theta, gap_i = x_i - x_c - h_i theta
void print_in_car_coordinates(const elevsim::ContinuousModel& cm, const std::vector<std::string>& outputs,
                              const elevsim::CarParameters& p) {
  try {
    const elevsim::RealisationComparison c = elevsim::test::compare_with_analytic_car(cm, outputs, p);
    std::printf(
        "  identified model in the car's coordinates (relative error, worst row or column): A %.2g, C %.2g, "
        "B_u %.2g, B_x %.2g\n",
        c.dynamics, c.outputs, c.input_columns.head(4).maxCoeff(), c.input_columns.tail(4).maxCoeff());
    const elevsim::test::ForceFeedthrough f = elevsim::test::force_feedthrough(cm, outputs, p);
    for (int r = 0; r < 2; ++r)
      std::printf("  feedthrough of the forces into %s: relative error %.2g\n", r == 0 ? "a_com" : "theta_ddot",
                  (f.identified.row(r) - f.car.row(r)).norm() / f.car.row(r).norm());
  } catch (const std::invalid_argument& e) {
    std::printf("  no common coordinates with the car: %s\n", e.what());
  }
}

// the zeros of the channel IM-SMC's equivalent control inverts, from its
// virtual force and moment v = [F; M] to its sliding function s (Eqs. 17-19),
// on its own model and on the analytic car with the same sliding function;
// the pair near 11 Hz is the one that decides the loop's IM-SMC
void print_sliding_zeros(const elevsim::ControllerSetup& s, const elevsim::CarParameters& p) {
  using namespace elevsim;
  const double dt = s.control_period_s;
  const ImSmcController law(*s.identified, s.identified_outputs, p, dt, s.actuator_lag_s, s.noise,
                            with_identified_reading(s.hand.get<ImSmcOptions>(), s.identified_reading));
  const DesignModel car = analytic_design_model(p, dt, s.actuator_lag_s);
  // s = [x_c' + lambda_x x_c; rho (theta' + lambda_theta theta)] on the car's performance rows
  Eigen::MatrixXd sigma(2, car.states());
  sigma.row(0) = car.Cp.row(1) + law.options().lambda_x * car.Cp.row(2);
  sigma.row(1) = law.options().rho_m * (car.Cp.row(4) + law.options().lambda_theta * car.Cp.row(5));
  const auto print = [](const char* what, const std::vector<ContinuousZero>& zeros) {
    std::printf("  zeros from v to s, %s (Hz/damping, 1-40 Hz):", what);
    for (const ContinuousZero& z : zeros)
      if (z.frequency_hz > 1 && z.frequency_hz < 40) std::printf(" %.2f/%.3f", z.frequency_hz, z.damping);
    std::printf("\n");
  };
  print("im-smc's model", transmission_zeros(law.A(), law.Bu() * law.allocation(), law.sliding(), dt));
  print("the analytic car", transmission_zeros(car.A, car.Bu * law.allocation(), sigma, dt));
}

}  // namespace

int main(int argc, char** argv) {
  using namespace elevsim;
  if (argc != 4 && argc != 5) return usage("three or four arguments expected");
  const std::string load = argv[1], seeds = argv[2], sensors = argv[3], commissioning = argc == 5 ? argv[4] : "paper";
  if (commissioning != "paper" && commissioning != "installation" && commissioning != "parked" &&
      commissioning != "moving")
    return usage("COMMISSIONING '" + commissioning + "' is not paper, installation, parked or moving");
  if (load != "light" && load != "heavy") return usage("LOAD '" + load + "' is not light or heavy");
  unsigned long first = 0, last = 0;
  try {
    const size_t dash = seeds.find('-');
    first = std::stoul(seeds.substr(0, dash));
    last = dash == std::string::npos ? first : std::stoul(seeds.substr(dash + 1));
  } catch (const std::exception&) {
    return usage("SEEDS '" + seeds + "' is not FIRST-LAST");
  }
  if (last < first) return usage("SEEDS '" + seeds + "': LAST is below FIRST");
  const double duration_s = 20, warmup_s = 2;  // the preparation's training record and the GA's warm-up
  try {
    std::printf("# im-smc's identification: commissioning %s\n", commissioning.c_str());
    std::printf("%-5s %-8s %4s %-8s %14s %18s %16s\n", "load", "sensors", "seed", "law", "engine_rms_m_s2",
                "identified_loop/engine", "analytic_loop/engine");
    for (unsigned long seed = first; seed <= last; ++seed) {
      CaseDescription c;
      c.car.load.load = load;
      c.control.sensors = sensors;
      c.rail.seed = seed;
      c.control.commissioning = commissioning == "installation" ? Commissioning::Installation : Commissioning::Paper;
      if (commissioning == "parked" || commissioning == "moving") c.control.experiment = commissioning;
      const EngineModel engine = load_engine(c.car);
      const CarParameters& p = engine.parameters();
      SharedPreparation shared;
      RailOptions train = c.rail;
      train.seed += kTrainingSeedOffset;
      // the identified model (im-smc's preparation, shared by lqg) and the analytic car: the two loops
      const ControllerSetup s = shared.prepare("im-smc", engine, c.control, c.rail, c.preparation).setup;
      const DesignModel identified = basis_design_model(p, s);
      const DesignModel car = analytic_design_model(p, s.control_period_s, s.actuator_lag_s);
      const Eigen::MatrixXd R = training_rail(train, engine, duration_s, s.control_period_s);
      ContinuousModel cm = to_continuous(*s.identified);
      if (s.identified_reading.block_mean_outputs)
        cm = with_point_sampled_outputs(cm, s.identified->dt, s.identified_reading.block_mean_subsample_s);
      print_in_car_coordinates(cm, s.identified_outputs, p);
      print_sliding_zeros(s, p);
      for (const std::string name : {"passive", "lqg", "im-smc"}) {
        const PreparedController prepared = shared.prepare(name, engine, c.control, c.rail, c.preparation);
        const auto law = make_controller(name, p, prepared.setup);
        const uint64_t noise_seed = seed + 101;
        const double on_identified =
            controller_training_cost(identified, p.u_max, *law, s.noise, R, noise_seed, warmup_s);
        const double on_car = controller_training_cost(car, p.u_max, *law, s.noise, R, noise_seed, warmup_s);
        CaseDescription on_engine = c;
        on_engine.controller = name;
        on_engine.rail = train;
        on_engine.duration_s = duration_s;
        on_engine.warmup_s = warmup_s;
        const double rms =
            run_prepared_case(engine, engine, on_engine, prepared).indicators["acceleration"]["rms"].get<double>();
        std::printf("%-5s %-8s %4lu %-8s %14.5f %18.3f %16.3f\n", load.c_str(), sensors.c_str(), seed, name.c_str(),
                    rms, on_identified / rms, on_car / rms);
        std::fflush(stdout);
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "elevsim_training_loop_study: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
