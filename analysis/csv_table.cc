#include "analysis/csv_table.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/input_error.h"

namespace elevsim {

void Table::add(std::string name, std::vector<double> values) {
  if (!columns.empty() && values.size() != rows())
    throw std::logic_error("Table::add: column " + name + " has a different length");
  names.push_back(std::move(name));
  columns.push_back(std::move(values));
}

bool Table::has(const std::string& name) const {
  for (const auto& n : names)
    if (n == name) return true;
  return false;
}

const std::vector<double>& Table::column(const std::string& name) const {
  for (size_t j = 0; j < names.size(); ++j)
    if (names[j] == name) return columns[j];
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw InputError("no column '" + name + "' (columns: " + known + ")");
}

std::string to_csv(const Table& t) {
  std::string out;
  for (size_t j = 0; j < t.names.size(); ++j) out += (j ? "," : "") + t.names[j];
  out += '\n';
  char buf[64];
  for (size_t i = 0; i < t.rows(); ++i) {
    for (size_t j = 0; j < t.columns.size(); ++j) {
      auto [p, ec] = std::to_chars(buf, buf + sizeof buf, t.columns[j][i], std::chars_format::general, 10);
      if (j) out += ',';
      out.append(buf, p);
    }
    out += '\n';
  }
  return out;
}

namespace {

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  std::string x;
  while (std::getline(ss, x, ',')) f.push_back(trim(x));
  if (!line.empty() && line.back() == ',') f.push_back("");
  return f;
}

bool parse_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  const char* b = s.data();
  if (*b == '+') ++b;
  auto [p, ec] = std::from_chars(b, s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size();
}

}  // namespace

Table read_csv(const std::filesystem::path& file, bool* header_found) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open");
  Table t;
  std::string line;
  int lineno = 0;
  bool first = true;
  size_t ncol = 0;
  if (header_found) *header_found = false;
  while (std::getline(in, line)) {
    ++lineno;
    if (lineno == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a UTF-8 byte-order mark
    const std::string l = trim(line);
    if (l.empty() || l[0] == '#') continue;
    auto fields = split(l);
    if (first) {
      first = false;
      ncol = fields.size();
      bool numeric = true;
      double v;
      for (const auto& f : fields) numeric = numeric && parse_number(f, v);
      t.columns.assign(ncol, {});
      if (!numeric) {
        t.names = fields;
        if (header_found) *header_found = true;
        continue;
      }
      for (size_t j = 0; j < ncol; ++j) t.names.push_back("column" + std::to_string(j + 1));
    }
    if (fields.size() != ncol)
      throw InputError(file.string() + ":" + std::to_string(lineno) + ": expected " + std::to_string(ncol) +
                       " fields, found " + std::to_string(fields.size()));
    for (size_t j = 0; j < ncol; ++j) {
      double v;
      if (!parse_number(fields[j], v) || !std::isfinite(v))
        throw InputError(file.string() + ":" + std::to_string(lineno) + ": column " + std::to_string(j + 1) + " ('" +
                         t.names[j] + "'): '" + fields[j] + "' is not a finite number");
      t.columns[j].push_back(v);
    }
    t.lines.push_back(lineno);
  }
  if (t.rows() == 0) throw InputError(file.string() + ": no data rows");
  return t;
}

double uniform_sample_time(const Table& t, const std::string& file, const std::string& time_column) {
  const std::string tc = time_column.empty() ? t.names.at(0) : time_column;
  if (!t.has(tc))
    throw InputError::about_fields("{time_column}: " + InputError::literal(file) + " has no column '" +
                                   InputError::literal(tc) + "'");
  const std::vector<double>& time = t.column(tc);
  if (time.size() < 3) throw InputError(file + ": fewer than 3 samples");
  const double dt = (time.back() - time.front()) / (time.size() - 1), first = time[1] - time[0];
  for (size_t i = 1; i < time.size(); ++i)
    if (std::abs(time[i] - time[i - 1] - first) > 1e-3 * std::abs(first))
      throw InputError::about_fields(InputError::literal(file) + ":" + std::to_string(t.lines.at(i)) +
                                     ": time column '" + InputError::literal(tc) + "' is not uniform" + " (step " +
                                     std::to_string(time[i] - time[i - 1]) + " s, first step " + std::to_string(first) +
                                     " s); resample, or give {dt}");
  if (!(first > 0)) throw InputError(file + ": time column '" + tc + "' does not increase");
  return dt;
}

}  // namespace elevsim
