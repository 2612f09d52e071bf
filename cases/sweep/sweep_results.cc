#include "cases/sweep/sweep_results.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "analysis/atomic_output.h"
#include "analysis/mat_file.h"
#include "analysis/vibration_metrics.h"
#include "cases/sweep/sweep_spec.h"
#include "common/input_error.h"
#include "common/number_text.h"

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
    for (const MetricSource& m : metric_sources()) {
      v.push_back(std::string(m.key) + "_max_" + m.csv_unit);
      v.push_back(std::string(m.key) + "_rms_" + m.csv_unit);
      v.push_back(std::string(m.key) + "_fp_" + m.csv_fp_unit);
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

std::string csv_number(double v) { return number_text(v, 8); }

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

namespace {
constexpr int kSweepResultsVersion = 2;  // the rows' columns and meaning; a journal of another version is not resumed

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> f;
  size_t start = 0;
  for (size_t tab; (tab = line.find('\t', start)) != std::string::npos; start = tab + 1)
    f.push_back(line.substr(start, tab - start));
  f.push_back(line.substr(start));
  return f;
}
}  // namespace

std::string resolved_cases_text(const SweepSpec& spec) {
  std::string t = "# elevsim sweep, results version " + std::to_string(kSweepResultsVersion) + ", warmup_s " +
                  csv_number(spec.warmup_s) + "\n";
  const auto& cols = sweep_parameter_columns();
  for (size_t i = 0; i < cols.size(); ++i) t += cols[i] + (i + 1 < cols.size() ? "\t" : "\n");
  for (const auto& c : spec.cases) {
    const auto& v = c.parameters;
    for (size_t i = 0; i < v.size(); ++i) t += v[i] + (i + 1 < v.size() ? "\t" : "\n");
  }
  return t;
}

void check_resume(const std::filesystem::path& dir, const SweepSpec& spec, const std::map<long, std::string>& done) {
  const std::string where = "--resume " + dir.string() + ": ";
  const auto& cols = sweep_parameter_columns();
  std::map<long, const SweepCase*> by_id;
  for (const auto& c : spec.cases) by_id[c.id] = &c;
  // the resolved cases the sweep started with
  if (std::ifstream in(dir / kResolvedCasesFile); in) {
    std::vector<std::string> was;
    for (std::string line; std::getline(in, line);) was.push_back(line);
    std::istringstream now(resolved_cases_text(spec));
    std::vector<std::string> is;
    for (std::string line; std::getline(now, line);) is.push_back(line);
    if (was.empty() || was[0] != is[0])
      throw InputError(where + "the sweep began as \"" + (was.empty() ? "" : was[0]) + "\", the file now gives \"" +
                       is[0] + "\" (another version or warm-up): resume only the sweep it began, or use another --out");
    if (was.size() != is.size())
      throw InputError(where + "the sweep began with " + std::to_string(was.size() > 2 ? was.size() - 2 : 0) +
                       " cases, the file now gives " + std::to_string(is.size() - 2) +
                       ": resume only the sweep it began, or use another --out");
    for (size_t k = 2; k < is.size(); ++k) {
      if (was[k] == is[k]) continue;
      const auto a = split_tabs(was[k]), b = split_tabs(is[k]);
      for (size_t i = 0; i < cols.size() && i < a.size() && i < b.size(); ++i)
        if (a[i] != b[i])
          throw InputError(where + "case " + std::to_string(k - 2) + " began with " + cols[i] + " " + a[i] +
                           ", the file now gives " + b[i] + ": resume only the sweep it began, or use another --out");
      throw InputError(where + "case " + std::to_string(k - 2) + " differs from the sweep it began");
    }
  }
  // every journal row is its case's, parameter by parameter
  for (const auto& [id, row] : done) {
    const auto it = by_id.find(id);
    if (it == by_id.end())
      throw InputError(where + "the journal holds case " + std::to_string(id) + ", which the sweep file (" +
                       std::to_string(spec.cases.size()) + " cases) does not name");
    const auto f = split_row(row);
    const auto& v = it->second->parameters;
    for (size_t i = 0; i < v.size(); ++i)
      if (i >= f.size() || f[i] != v[i])
        throw InputError(where + "the journal's case " + std::to_string(id) + " has " + cols[i] + " " +
                         (i < f.size() ? f[i] : std::string("(none)")) + ", the sweep file gives " + v[i] +
                         ": resume only the sweep it began, or use another --out");
  }
}

std::string sweep_csv_unit(const std::string& column) {
  const auto ends = [&](const std::string& tail) {
    return column.size() >= tail.size() && column.compare(column.size() - tail.size(), tail.size(), tail) == 0;
  };
  for (const char* t :
       {"load", "rail", "controller", "noise", "adapt", "experiment", "design_model", "status", "error"})
    if (column == t) return "text";
  for (const MetricSource& m : metric_sources()) {
    const std::string k = m.key;
    if (column == k + "_max_" + m.csv_unit || column == k + "_rms_" + m.csv_unit) return m.unit;
    if (column == k + "_fp_" + m.csv_fp_unit) {
      std::string u = "(";  // appended: GCC 12's -Wrestrict misreads "(" + std::string here
      u.append(m.unit).append(")^2/Hz");
      return u;
    }
  }
  if (ends("_m_s2") || ends("_mps2")) return "m/s^2";
  if (ends("_mps3")) return "m/s^3";
  if (ends("_mps")) return "m/s";
  if (ends("_kg")) return "kg";
  if (ends("_n")) return "N";
  if (ends("_w")) return "W";
  if (ends("_s")) return "s";
  if (ends("_m")) return "m";
  return "1";  // case, seed, noise_scale
}

long write_results(const std::filesystem::path& dir, const std::map<long, std::string>& done, const std::string& format,
                   std::string* written) {
  std::string csv;
  for (const auto& n : sweep_parameter_columns()) csv += n + ",";
  const auto& ic = indicator_columns();
  for (size_t i = 0; i < ic.size(); ++i) csv += ic[i] + (i + 1 < ic.size() ? "," : "\n");
  long failed = 0;
  for (const auto& [id, row] : done) {
    csv += row + "\n";
    if (row_failed(row)) ++failed;
  }
  const std::string name = format == "mat" ? "results.mat" : "results.csv";
  if (written) *written = name;
  if (format != "mat") {
    write_file_atomically(dir / name, csv);
    return failed;
  }
  const std::filesystem::path staged = dir / ".results.mat.partial";  // then renamed: atomic
  write_mat(staged, {mat_table_from_csv("results", csv, sweep_csv_unit)});
  std::filesystem::rename(staged, dir / name);
  return failed;
}

std::map<long, std::string> merged_journals(const SweepSpec& spec, const std::string& file,
                                            const std::vector<std::string>& dirs) {
  std::map<long, std::string> done;
  for (const auto& d : dirs) {
    const std::filesystem::path j = std::filesystem::path(d) / "journal.tsv";
    if (!std::filesystem::exists(j)) throw InputError(d + ": no journal.tsv (not a sweep folder)");
    for (const auto& [id, row] : read_journal(j)) {
      const auto it = done.find(id);
      if (it != done.end() && it->second != row)
        throw InputError(d + ": case " + std::to_string(id) + " differs from another shard's");
      done[id] = row;
    }
  }
  std::vector<long> missing;
  for (const auto& c : spec.cases)
    if (!done.count(c.id)) missing.push_back(c.id);
  if (!missing.empty())
    throw InputError(std::to_string(missing.size()) + " of " + std::to_string(spec.cases.size()) +
                     " cases are in no shard (first: case " + std::to_string(missing.front()) + ")");
  if (done.size() != spec.cases.size()) throw InputError("the shards hold cases that " + file + " does not name");
  return done;
}

std::map<long, std::string> open_sweep_folder(const SweepFolderRequest& a, const SweepSpec& spec,
                                              const std::filesystem::path& dir) {
  const std::filesystem::path journal = dir / "journal.tsv";
  if (a.resume && a.overwrite)
    throw InputError::about_fields("{resume} and {overwrite}: finish the sweep, or replace it; not both");
  if (std::filesystem::exists(journal) && !a.resume && !a.overwrite)
    throw InputError::about_fields("{out} " + InputError::literal(a.out) +
                                   " holds a sweep already (journal.tsv): {resume} to finish it, or another {out}");
  if (a.resume && !std::filesystem::exists(journal))
    throw InputError::about_fields("{resume}: {out} " + InputError::literal(a.out) +
                                   " holds no sweep (no journal.tsv)");
  std::map<long, std::string> done = a.resume ? read_journal(journal) : std::map<long, std::string>{};
  if (a.resume) {
    check_resume(dir, spec, done);
  } else if (a.make) {
    check_output_folder_free(dir, a.overwrite, "out");
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    mark_results_folder(dir);
    write_file_atomically(dir / kResolvedCasesFile, resolved_cases_text(spec));
  }
  return done;
}

}  // namespace elevsim
