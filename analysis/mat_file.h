#pragma once
// Tables as MATLAB MAT-files (version 5, uncompressed, through matio:
// Debian's libmatio-dev), readable by MATLAB's load and SciPy's loadmat.
// Each table is one struct variable: a field per column (an N x 1 double, or
// an N x 1 cell of strings for a text column), and a field `units`, a struct
// with the same field names holding each column's SI unit as text:
//   r = load('timeseries.mat'); ts = r.timeseries;
//   plot(ts.t, ts.a_com); xlabel(['t (' ts.units.t ')']);

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "analysis/csv_table.h"

namespace elevsim {

struct MatColumn {
  std::string name;  // a MATLAB identifier (matlab_field_name)
  std::string unit;
  std::vector<double> values;     // a numeric column
  std::vector<std::string> text;  // a text column (values empty)
  bool is_text() const { return values.empty() && !text.empty(); }
};

struct MatTable {
  std::string name;  // the variable's name
  std::vector<MatColumn> columns;
};

// a valid MATLAB field name for a column: letters, digits and '_', starting
// with a letter, at most 63 characters, not a keyword ("case" -> "case_")
std::string matlab_field_name(const std::string& column);

// a numeric table, each column's unit from unit_of(name)
MatTable mat_table(const std::string& name, const Table& t,
                   const std::function<std::string(const std::string&)>& unit_of);
// a CSV text with a header row: a column whose every field is a number (or
// empty: NaN) is numeric, any other is text; a field in double quotes may hold
// commas ("" in it: one quote)
MatTable mat_table_from_csv(const std::string& name, const std::string& csv,
                            const std::function<std::string(const std::string&)>& unit_of);

// writes the tables to `file`; throws std::runtime_error naming the file
void write_mat(const std::filesystem::path& file, const std::vector<MatTable>& tables);
// reads one table written by write_mat back (for tests and checks); throws
// std::runtime_error naming the file and the variable
MatTable read_mat(const std::filesystem::path& file, const std::string& name);

}  // namespace elevsim
