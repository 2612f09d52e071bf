#include "apps/sweep_results.h"

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "analysis/atomic_output.h"
#include "apps/sweep_spec.h"

namespace elevsim {

std::vector<std::string> split_row(const std::string& row) {
  std::vector<std::string> f;
  std::string cur;
  bool quoted = false;
  for (char ch : row) {
    if (ch == '"')
      quoted = !quoted;
    else if (ch == ',' && !quoted)
      f.push_back(cur), cur.clear();
    else
      cur += ch;
  }
  f.push_back(cur);
  return f;
}

bool row_failed(const std::string& row) {
  const auto f = split_row(row);
  return f.size() >= 2 && f[f.size() - 2] == "failed";  // the status column, before the error
}

int exit_status(long failed) { return failed == 0 ? 0 : 100 + static_cast<int>(std::min<long>(failed, 100)); }

const std::vector<std::string>& indicator_columns() {
  static const std::vector<std::string> c = [] {
    std::vector<std::string> v;
    // indicator, unit of max and rms, unit of the PSD peak fp
    const char* ind[][3] = {{"acceleration", "m_s2", "m2_s4_per_hz"},
                            {"displacement", "m", "m2_per_hz"},
                            {"angle", "rad", "rad2_per_hz"},
                            {"angular_acceleration", "rad_s2", "rad2_s4_per_hz"},
                            {"floor_acceleration", "m_s2", "m2_s4_per_hz"}};
    for (const auto& i : ind) {
      v.push_back(std::string(i[0]) + "_max_" + i[1]);
      v.push_back(std::string(i[0]) + "_rms_" + i[1]);
      v.push_back(std::string(i[0]) + "_fp_" + i[2]);
    }
    for (const char* k : {"floor_max_pk_pk_m_s2", "floor_a95_pk_pk_m_s2", "floor_wd_rms_m_s2", "force_max_n",
                          "force_rms_n", "power_w", "status", "error"})
      v.push_back(k);
    return v;
  }();
  return c;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return q + "\"";
}

std::string csv_number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.8g", v);
  return b;
}

std::map<long, std::string> read_journal(const std::filesystem::path& p) {
  const size_t fields = sweep_parameter_columns().size() + indicator_columns().size();
  std::map<long, std::string> done;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    // a last line without its '\n' was cut by a kill (a failed row cut in its
    // message still has every field): its case is computed again
    if (in.eof()) break;
    const auto tab = line.find('\t');
    if (tab == std::string::npos || split_row(line.substr(tab + 1)).size() != fields) continue;
    try {
      done[std::stol(line.substr(0, tab))] = line.substr(tab + 1);
    } catch (const std::exception&) {
    }
  }
  return done;
}

void drop_cut_line(const std::filesystem::path& journal) {
  if (!std::filesystem::exists(journal)) return;
  std::ifstream in(journal, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  const size_t end = text.rfind('\n');
  in.close();
  if (text.size() != (end == std::string::npos ? 0 : end + 1))
    std::filesystem::resize_file(journal, end == std::string::npos ? 0 : end + 1);
}

long write_results(const std::filesystem::path& dir, const std::map<long, std::string>& done) {
  std::string csv;
  for (const auto& n : sweep_parameter_columns()) csv += n + ",";
  const auto& ic = indicator_columns();
  for (size_t i = 0; i < ic.size(); ++i) csv += ic[i] + (i + 1 < ic.size() ? "," : "\n");
  long failed = 0;
  for (const auto& [id, row] : done) {
    csv += row + "\n";
    if (row_failed(row)) ++failed;
  }
  write_file_atomically(dir / "results.csv", csv);
  return failed;
}

}  // namespace elevsim
