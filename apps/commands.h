#pragma once
// The subcommands of elevsim: each registers its flags and returns a runner.

#include <CLI/CLI.hpp>
#include <functional>

namespace elevsim {

struct Command {
  CLI::App* sub;             // the subcommand's parser
  std::function<int()> run;  // runs it after parsing
};

Command add_run_command(CLI::App& app);
Command add_crosscheck_command(CLI::App& app);
Command add_ride_command(CLI::App& app);
Command add_identify_command(CLI::App& app);
Command add_compare_command(CLI::App& app);
Command add_benchmark_command(CLI::App& app);
Command add_render_command(CLI::App& app);
Command add_sweep_command(CLI::App& app);
Command add_sweep_merge_command(CLI::App& app);
Command add_trip_command(CLI::App& app);

}  // namespace elevsim
