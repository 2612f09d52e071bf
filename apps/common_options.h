#pragma once
// Flags shared by the subcommands: the car (model and load case), the rail and
// the control settings, into the case options (cases/case_options.h).

#include <CLI/CLI.hpp>

#include "cases/case_options.h"

namespace elevsim {

void add_car_options(CLI::App& app, CarOptions& o);
void add_control_options(CLI::App& app, ControlOptions& o);
void add_rail_options(CLI::App& app, RailOptions& o);
extern const char* const kRailHelp;

}  // namespace elevsim
