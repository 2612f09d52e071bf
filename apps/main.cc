// elevsim: lateral vibration of high-speed elevator cars, on MuJoCo.
#include <algorithm>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "analysis/interrupt_cleanup.h"
#include "apps/commands.h"
#include "apps/flag_names.h"
#include "common/closest_name.h"
#include "common/input_error.h"
#include "plugin/simulation_error.h"
#include "version.h"  // written at build time (apps/version.cmake)

namespace {

// the first word when it is not a subcommand: its name and the closest subcommand's
std::string unknown_subcommand_message(const CLI::App& app, const std::string& word) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    names.push_back(sub->get_name());
  const std::string closest = elevsim::closest_name(word, names);
  return "elevsim: error: unknown subcommand '" + word + "'" +
         (closest.empty() ? "" : " (the closest is '" + closest + "')") + "\n(elevsim --help lists the subcommands)\n";
}

// the first --flag of args that sub does not know, with the closest flag it
// knows; empty when every flag is known
std::string unknown_flag_message(const CLI::App& sub, const std::vector<std::string>& args) {
  for (const std::string& arg : args) {
    if (arg == "--") break;  // what follows is not a flag
    if (arg.size() < 3 || arg.compare(0, 2, "--") != 0) continue;
    const std::string flag = arg.substr(0, arg.find('='));
    if (flag == "--help" || flag == "--version" || sub.get_option_no_throw(flag) != nullptr) continue;
    std::vector<std::string> flags;
    for (const CLI::Option* o : sub.get_options())
      for (const std::string& name : o->get_lnames()) flags.push_back("--" + name);
    const std::string closest = elevsim::closest_name(flag, flags);
    return "elevsim: error: " + sub.get_name() + ": unknown flag '" + flag + "'" +
           (closest.empty() ? "" : " (the closest is '" + closest + "')") + "\n(elevsim " + sub.get_name() +
           " --help lists the flags)\n";
  }
  return "";
}

// one example per subcommand, at the end of its --help
const char* example_of(const std::string& sub) {
  static const std::pair<const char*, const char*> examples[] = {
      {"crosscheck", "elevsim crosscheck --load light --out crosscheck-light"},
      {"run", "elevsim run --controller im-smc --load heavy --duration 30 --seed 2 --out run-heavy"},
      {"ride", "elevsim ride --data run-heavy/timeseries.csv --column a_floor --time t"},
      {"identify", "elevsim identify --load light --experiment parked --out identify-light"},
      {"compare", "elevsim compare --load both --controllers passive,ga-lqr,im-smc --seed 1 --out compare"},
      {"benchmark", "elevsim benchmark --load both --seeds 1-20 --sensors typical --out benchmark"},
      {"render", "elevsim render --compare passive,im-smc --duration 16 --start 10 --out passive-vs-im-smc.mp4"},
      {"sweep", "elevsim sweep models/sweeps/smoke.toml --jobs 2 --out sweep"},
      {"sweep-merge", "elevsim sweep-merge models/sweeps/smoke.toml shard-1 shard-2 --out sweep"},
      {"trip", "elevsim trip --trip height=400,speed=10,acceleration=1,jerk=1.5 --controller im-smc --out trip"}};
  for (const auto& [name, example] : examples)
    if (sub == name) return example;
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  elevsim::install_interrupt_cleanup();  // first: every thread started after it leaves the signals to it
  CLI::App app{
      "elevsim: simulator of the lateral vibration of a high-speed elevator car (6-DOF car on four "
      "guide-shoe rollers, MuJoCo engine) and of its active control.\nUnits are SI throughout."};
  app.set_version_flag("--version", std::string("elevsim ") + ELEVSIM_VERSION + " (commit " + ELEVSIM_COMMIT + ")");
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
  for (const auto& c : commands)
    if (const char* example = example_of(c.sub->get_name())) c.sub->footer(std::string("\nExample:\n  ") + example);
  if (argc > 1 && argv[1][0] != '-') {
    const std::string word = argv[1];
    const auto chosen =
        std::find_if(commands.begin(), commands.end(), [&](const auto& c) { return c.sub->get_name() == word; });
    const std::string message =
        chosen == commands.end() ? unknown_subcommand_message(app, word)
                                 : unknown_flag_message(*chosen->sub, std::vector<std::string>(argv + 2, argv + argc));
    if (!message.empty()) {
      std::cerr << message;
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
