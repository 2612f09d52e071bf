#pragma once
// Results are written atomically, folder by folder: every file of a command
// goes to a staging folder beside the output folder, and the staging folder is
// renamed into place in one step once the command has succeeded. A failed run
// leaves no output; an interrupted one (SIGINT, SIGTERM) has its staging
// removed (analysis/interrupt_cleanup.h). An output folder that holds files
// is refused before the work starts, unless the command was told to overwrite
// it: then it is replaced whole at the commit, and only if it is a results
// folder of this program (it holds the marker file kResultsMarker).

#include <filesystem>
#include <string>
#include <vector>

namespace elevsim {

// the file every output folder holds, so that --overwrite only ever replaces a results folder
inline constexpr const char* kResultsMarker = ".elevsim-results";
// writes kResultsMarker into dir (a staging folder, or a sweep's working folder)
void mark_results_folder(const std::filesystem::path& dir);

// the hidden name beside `target` that this process stages it under:
// .NAME<tag><pid><extension> in target's folder (absolute), e.g. ".out.partial-42"
std::filesystem::path hidden_sibling(const std::filesystem::path& target, const std::string& tag,
                                     const std::string& extension = "");

// {field} (a field of common/input_error.h, e.g. "out") named `path`, checked
// before any work: not empty, not the file system's root, the home folder, the
// working folder or one of its parents, its parent folder existing (unless
// the command creates it); a trailing slash is dropped. Returns the path
// without it.
std::filesystem::path checked_output_path(const std::filesystem::path& path, const std::string& field,
                                          bool parent_must_exist = true);

// a file output ({field}: render's video, crosscheck's --json), checked before
// any work: checked_output_path, not a folder, and missing unless overwrite
void check_output_file(const std::filesystem::path& file, bool overwrite, const std::string& field,
                       bool parent_must_exist = true);

// refused unless `dir` is missing, an empty folder, or (overwrite) a results
// folder of this program; an InputError naming {field}
void check_output_folder_free(const std::filesystem::path& dir, bool overwrite, const std::string& field);

class OutputFolder {
 public:
  // dir: the command's {out}; a bad one (checked_output_path,
  // check_output_folder_free) is an InputError naming it
  explicit OutputFolder(std::filesystem::path dir, bool overwrite = false);
  ~OutputFolder();  // removes the staging folder if commit() was not reached
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // path of a file to write, inside the staging folder
  std::filesystem::path staged(const std::string& name);
  // renames the staging folder to the output folder in one step (an old one,
  // with overwrite, moved aside first and removed after); on a failure the old
  // folder is put back and nothing new is left
  void commit();
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_, staging_;
  bool overwrite_;
  bool committed_ = false;
};

// writes text to path through a temporary file and a rename
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace elevsim
