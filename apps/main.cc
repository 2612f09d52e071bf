// elevsim: lateral vibration of high-speed elevator cars, on MuJoCo.
#include <iostream>
#include <vector>

#include "analysis/input_error.h"
#include "apps/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"elevsim: simulator of the lateral vibration of a high-speed elevator car (6-DOF car on four "
               "guide-shoe rollers, MuJoCo engine) and of its active control.\nUnits are SI throughout."};
  app.require_subcommand(1, 1);
  app.failure_message(CLI::FailureMessage::help);
  const std::vector<elevsim::Command> commands = {elevsim::add_crosscheck_command(app),
                                                  elevsim::add_run_command(app), elevsim::add_ride_command(app),
                                                  elevsim::add_identify_command(app), elevsim::add_compare_command(app),
                                                  elevsim::add_render_command(app), elevsim::add_sweep_command(app),
                                                  elevsim::add_sweep_merge_command(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    for (const auto& c : commands)
      if (c.sub->parsed()) return c.run();
  } catch (const elevsim::InputError& e) {
    std::cerr << "elevsim: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "elevsim: failed: " << e.what() << "\n";
    return 1;
  }
  return 2;
}
