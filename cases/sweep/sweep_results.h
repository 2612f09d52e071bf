#pragma once
// The table of a sweep: results.csv's columns, its rows as they are kept in
// DIR/journal.tsv (one "id<TAB>row" line per finished case) and the table
// written from them in case order.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "cases/sweep/sweep_spec.h"

namespace elevsim {

// indicator columns of results.csv, after the parameters (SI units in the names)
const std::vector<std::string>& indicator_columns();
// the fields of a results row (quotes respected, removed)
std::vector<std::string> split_row(const std::string& row);
// the row's status column says "failed"
bool row_failed(const std::string& row);
// a field quoted for CSV when it holds a comma, a quote or a line break
std::string csv_field(const std::string& s);
// a number as results.csv writes it (%.8g)
std::string csv_number(double v);
// 0 when every case passed, else 100 + the number failed (at most 200)
int exit_status(long failed);

// the whole rows of a journal by case id (a line cut by a kill is left out)
std::map<long, std::string> read_journal(const std::filesystem::path& p);
// a last line cut by a kill dropped from the journal (not ended with a '\n',
// which would make it a whole row for a later --resume)
void drop_cut_line(const std::filesystem::path& journal);

// the sweep's resolved cases as DIR/cases.tsv holds them: a first line naming
// the results version and the warm-up, then the parameter columns and one row
// per case, tab-separated
inline constexpr const char* kResolvedCasesFile = "cases.tsv";
std::string resolved_cases_text(const SweepSpec& spec);

// what --resume checks before it computes anything: the resolved cases against
// DIR/cases.tsv (when the sweep wrote one), and every journal row against its
// case's full parameters; an InputError naming what changed
void check_resume(const std::filesystem::path& dir, const SweepSpec& spec, const std::map<long, std::string>& done);
// DIR/results.csv, in case order, or with format "mat" DIR/results.mat (a
// MATLAB struct `results`, a field per column with its unit, sweep_csv_unit),
// each written atomically; returns the number of failed cases, and the file's
// name in `written`
long write_results(const std::filesystem::path& dir, const std::map<long, std::string>& done,
                   const std::string& format = "csv", std::string* written = nullptr);
// sweep-merge: the journals of the shards' folders `dirs` joined by case id;
// an InputError for a folder without one, a case two shards give differently,
// a case of the sweep file `file` (spec) in no shard, or one it does not name
std::map<long, std::string> merged_journals(const SweepSpec& spec, const std::string& file,
                                            const std::vector<std::string>& dirs);
// how a sweep's folder is opened: its {out} as given, {resume} a stopped
// sweep, {overwrite} an earlier one; `make`: this process makes a new folder
// (MPI's first rank)
struct SweepFolderRequest {
  std::string out;
  bool resume = false, overwrite = false, make = true;
};
// the sweep's folder `dir` (the journal grows in it): a resumed sweep's
// checked against the spec (check_resume) and its rows done so far returned;
// else made afresh with the resolved cases (kResolvedCasesFile). Before
// anything is computed; an InputError naming the flag's field for a folder
// that does not fit the request.
std::map<long, std::string> open_sweep_folder(const SweepFolderRequest& a, const SweepSpec& spec,
                                              const std::filesystem::path& dir);
// the unit of a results.csv column ("text" for a text column, "1" for a count or a factor)
std::string sweep_csv_unit(const std::string& column);

}  // namespace elevsim
