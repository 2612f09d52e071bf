// elevsim crosscheck: the analytic 6-DOF model against the engine model.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "analysis/atomic_output.h"
#include "apps/commands.h"
#include "apps/common_options.h"
#include "apps/flag_checks.h"
#include "apps/progress_bar.h"
#include "cases/crosscheck_figures.h"
#include "common/input_error.h"
#include "plugin/crosscheck.h"

namespace elevsim {

namespace {

struct CrosscheckArgs {
  CarOptions car;
  RailOptions rail;
  double duration_s = 10;
  std::string json;
  std::string out;
  bool overwrite = false;  // --overwrite: replace a results folder (file) that --out names
};

int run(const CrosscheckArgs& a) {
  std::unique_ptr<OutputFolder> out;
  if (!a.json.empty()) check_output_file(a.json, a.overwrite, "json");  // before the work, as --out
  if (!a.out.empty()) out = std::make_unique<OutputFolder>(a.out, a.overwrite);
  const EngineModel engine = load_engine(a.car);
  const auto rail = build_rail(a.rail, engine, a.duration_s);
  CrosscheckOptions opt;
  opt.duration_s = a.duration_s;
  const CrosscheckResult r = run_crosscheck(engine, *rail, opt);

  std::printf("elevsim crosscheck: %s car (m_c %.0f kg, I_c %.0f kg m^2), timestep %g s, %s\n", a.car.load.load.c_str(),
              engine.parameters().m_c, engine.parameters().I_c, engine.timestep(),
              engine.model()->opt.integrator == mjINT_RK4 ? "RK4" : "Euler");
  std::printf("  %-5s %12s %10s %12s %10s %9s %9s\n", "mode", "analytic_hz", "zeta", "engine_hz", "zeta", "df %",
              "dzeta %");
  double worst = 0;
  for (size_t i = 0; i < r.analytic.size() && i < r.engine.size(); ++i) {
    const double df = 100 * (r.engine[i].frequency_hz / r.analytic[i].frequency_hz - 1);
    const double dz = 100 * (r.engine[i].zeta / r.analytic[i].zeta - 1);
    worst = std::max({worst, std::abs(df), std::abs(dz)});
    std::printf("  %-5zu %12.5f %10.5f %12.5f %10.5f %9.2e %9.2e\n", i + 1, r.analytic[i].frequency_hz,
                r.analytic[i].zeta, r.engine[i].frequency_hz, r.engine[i].zeta, df, dz);
  }
  std::printf("  largest relative difference of a frequency or damping ratio: %.2e %%\n", worst);
  std::printf("  car acceleration NRMSE, engine vs analytic, %g s of %s: %.3e\n", a.duration_s,
              rail->describe().c_str(), r.acceleration_nrmse);
  std::printf("  amplitude study (rail scaled): %10s %14s %12s\n", "scale", "max|theta| rad", "NRMSE");
  for (const auto& p : r.sweep)
    std::printf("                                %10g %14.3e %12.3e\n", p.scale, p.theta_max_rad, p.acceleration_nrmse);

  const nlohmann::json j = to_json(r, engine);
  if (out) {
    write_file_atomically(out->staged("crosscheck.json"), j.dump(2) + "\n");
    write_file_atomically(out->staged("crosscheck_response.csv"), to_csv(r.response));
    if (!plot_crosscheck(r, a.car.load.load + " car, passive, " + conditions_text({}, a.rail, false), *out))
      std::cerr << "elevsim: gnuplot not found: PNG figures skipped\n";
    out->commit();
    std::printf(
        "wrote %s/{crosscheck.json, crosscheck_response.csv, crosscheck_response.png, "
        "crosscheck_amplitude.png}\n",
        a.out.c_str());
  }
  if (!a.json.empty()) write_file_atomically(a.json, j.dump(2) + "\n");  // last: nothing can fail after it
  return 0;
}

}  // namespace

Command add_crosscheck_command(CLI::App& app) {
  auto a = std::make_shared<CrosscheckArgs>();
  CLI::App* sub =
      app.add_subcommand("crosscheck",
                         "compare the analytic 6-DOF model with the engine model: natural frequencies and damping "
                         "ratios (engine: mjd_transitionFD), car acceleration under the same rail, and an amplitude "
                         "study of where the linear model departs from the engine");
  add_car_options(*sub, a->car);
  add_rail_options(*sub, a->rail);
  sub->add_option("--duration", a->duration_s, "time response length (s)")->check(positive("s"))->capture_default_str();
  sub->add_option("--json", a->json, "write the result as JSON to this file");
  sub->add_option("--out", a->out, "folder for crosscheck.json, the response CSV and PNG figures");
  sub->add_flag("--overwrite", a->overwrite,
                "replace --out and --json if they exist (only a results folder of elevsim)");
  return {sub, [a] { return run(*a); }};
}

}  // namespace elevsim
