#pragma once
// Numeric tables: one header row of column names (with units, e.g. "a_com_m_s2"
// or documented in the README), then one row per sample.

#include <filesystem>
#include <string>
#include <vector>

namespace elevsim {

struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  // columns[j][i]: column j, row i
  std::vector<int> lines;                    // file line of each row (read_csv only)

  size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
  void add(std::string name, std::vector<double> values);
  const std::vector<double>& column(const std::string& name) const;  // throws InputError
  bool has(const std::string& name) const;
};

std::string to_csv(const Table& t);

// Reads a numeric CSV file. The first row is a header if any field in it is not
// a number (then `header_found` is true); blank lines and lines starting with
// '#' are skipped. Throws InputError naming the file, line and column of a
// field that is not a finite number, or of a row with the wrong field count.
Table read_csv(const std::filesystem::path& file, bool* header_found = nullptr);

// The sample time of a table's time column (time_column empty: the first
// column). Throws InputError naming the file and line where the steps are not
// uniform (within 0.1%), or when there are fewer than 3 samples.
double uniform_sample_time(const Table& t, const std::string& file, const std::string& time_column);

}  // namespace elevsim
