// elevsim: lateral vibration of high-speed elevator cars, on MuJoCo.
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "analysis/interrupt_cleanup.h"
#include "apps/commands.h"
#include "apps/flag_names.h"
#include "common/input_error.h"
#include "plugin/simulation_error.h"

namespace {

// edit distance (insertions, deletions, substitutions) between a and b
size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// the first word when it is not a subcommand: its name and the closest subcommand's
std::string unknown_subcommand_message(const CLI::App& app, const std::string& word) {
  std::string closest;
  size_t best = std::string::npos;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    if (const size_t d = edit_distance(word, sub->get_name()); d < best) best = d, closest = sub->get_name();
  return "elevsim: error: unknown subcommand '" + word + "'" +
         (closest.empty() ? "" : " (the closest is '" + closest + "')") + "\n(elevsim --help lists the subcommands)\n";
}

}  // namespace

int main(int argc, char** argv) {
  elevsim::install_interrupt_cleanup();  // first: every thread started after it leaves the signals to it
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
  if (argc > 1 && argv[1][0] != '-') {
    const std::string word = argv[1];
    bool known = false;
    for (const auto& c : commands) known = known || c.sub->get_name() == word;
    if (!known) {
      std::cerr << unknown_subcommand_message(app, word);
      return 2;
    }
  }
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
