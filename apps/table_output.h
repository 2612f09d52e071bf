#pragma once
// --format csv|mat: the table a command writes (a run's or a trip's time
// series, a benchmark's cases) as CSV or as a MATLAB MAT-file
// (analysis/mat_file.h: one struct named as the file, a field per column and
// its units).

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "analysis/atomic_output.h"
#include "analysis/csv_table.h"

namespace elevsim {

void add_format_option(CLI::App& app, std::string& format, const std::string& what);

// writes the table into the output folder as STEM.csv or STEM.mat (struct
// STEM), each column's unit from unit_of; returns the file's name
std::string write_table(const std::string& format, OutputFolder& out, const std::string& stem, const Table& t,
                        const std::function<std::string(const std::string&)>& unit_of);
// the same for a table already in CSV form (text columns allowed)
std::string write_csv_table(const std::string& format, OutputFolder& out, const std::string& stem,
                            const std::string& csv, const std::function<std::string(const std::string&)>& unit_of);

}  // namespace elevsim
