#include "apps/table_output.h"

#include "analysis/mat_file.h"

namespace elevsim {

void add_format_option(CLI::App& app, std::string& format, const std::string& what) {
  app.add_option("--format", format,
                 "file format of " + what +
                     ": csv, or mat (a MATLAB MAT-file, version 5: one struct of the columns, N x 1 each, with "
                     "their SI units in its field units; MATLAB's load, SciPy's loadmat)")
      ->check(CLI::IsMember({"csv", "mat"}))
      ->capture_default_str();
}

std::string write_table(const std::string& format, OutputFolder& out, const std::string& stem, const Table& t,
                        const std::function<std::string(const std::string&)>& unit_of) {
  if (format != "mat") {
    write_file_atomically(out.staged(stem + ".csv"), to_csv(t));
    return stem + ".csv";
  }
  write_mat(out.staged(stem + ".mat"), {mat_table(stem, t, unit_of)});
  return stem + ".mat";
}

std::string write_csv_table(const std::string& format, OutputFolder& out, const std::string& stem,
                            const std::string& csv, const std::function<std::string(const std::string&)>& unit_of) {
  if (format != "mat") {
    write_file_atomically(out.staged(stem + ".csv"), csv);
    return stem + ".csv";
  }
  write_mat(out.staged(stem + ".mat"), {mat_table_from_csv(stem, csv, unit_of)});
  return stem + ".mat";
}

}  // namespace elevsim
