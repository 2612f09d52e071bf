#pragma once
// Flags shared by the subcommands: the car (model and load case), the rail and
// the control settings, into the case options (cases/case_options.h).

#include <CLI/CLI.hpp>

#include "cases/case_options.h"
#include "cases/case_pipeline.h"
#include "cases/controller_preparation.h"

namespace elevsim {

void add_car_options(CLI::App& app, CarOptions& o);
void add_control_options(CLI::App& app, ControlOptions& o);
void add_rail_options(CLI::App& app, RailOptions& o);
extern const char* const kRailHelp;
// --trip TEXT: a whole trip through the shaft instead of a constant --speed
void add_trip_option(CLI::App& app, std::string& text);
// after parsing: the --trip text into c (the record's duration and the
// indicators' start follow the trip), errors naming the key; --duration,
// --warmup and --speed refused beside it; the shaft's default rail
// (kDefaultShaftRail) when --rail is not given. Nothing without --trip.
void apply_trip_option(const CLI::App& app, const std::string& text, CaseDescription& c);
// --identified and every tuned part's file flag (controllers/tuning/tuned_part.h:
// --weights, --smc-parameters, --skyhook-gains), into prep; the scopes end
// the helps (", for every load")
void add_preparation_file_options(CLI::App& app, PreparationOptions& prep, const std::string& identified_scope = "",
                                  const std::string& tuned_scope = "");
// --out, a results folder (its default shown), and --overwrite
void add_output_options(CLI::App& app, std::string& out, bool& overwrite);

}  // namespace elevsim
