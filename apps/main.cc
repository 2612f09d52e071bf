// elevsim: lateral vibration of high-speed elevator cars, on MuJoCo.
#include <iostream>
#include <vector>

#include "apps/commands.h"
#include "apps/flag_names.h"
#include "common/input_error.h"
#include "plugin/simulation_error.h"

int main(int argc, char** argv) {
  CLI::App app{
      "elevsim: simulator of the lateral vibration of a high-speed elevator car (6-DOF car on four "
      "guide-shoe rollers, MuJoCo engine) and of its active control.\nUnits are SI throughout."};
  app.require_subcommand(1, 1);
  // one line naming the flag and what it allows, and where the flags are listed
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return "elevsim: error: " + std::string(e.what()) + "\n(elevsim SUBCOMMAND --help lists the flags)\n";
  });
  elevsim::route_engine_messages();
  const std::vector<elevsim::Command> commands = {
      elevsim::add_crosscheck_command(app), elevsim::add_run_command(app),     elevsim::add_ride_command(app),
      elevsim::add_identify_command(app),   elevsim::add_compare_command(app), elevsim::add_benchmark_command(app),
      elevsim::add_render_command(app),     elevsim::add_sweep_command(app),   elevsim::add_sweep_merge_command(app),
      elevsim::add_trip_command(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    for (const auto& c : commands)
      if (c.sub->parsed()) return c.run();
  } catch (const elevsim::SimulationError& e) {
    std::cerr << "elevsim: the engine could not integrate the run: " << e.what() << "\n";
    return elevsim::kSimulationErrorStatus;
  } catch (const elevsim::InputError& e) {
    std::cerr << "elevsim: error: " << elevsim::user_message(e) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "elevsim: failed: " << e.what() << "\n";
    return 1;
  }
  return 2;
}
