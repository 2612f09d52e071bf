#pragma once
// Results are written atomically: every file of a command goes to a staging
// folder next to the output folder and is renamed into place only when the
// command has succeeded, so a failed run leaves no partial output.

#include <filesystem>
#include <string>
#include <vector>

namespace elevsim {

class OutputFolder {
 public:
  // dir: the command's {out} (common/input_error.h); a bad one is an InputError naming it
  explicit OutputFolder(std::filesystem::path dir);
  ~OutputFolder();  // removes the staging folder if commit() was not reached
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // path of a file to write, inside the staging folder
  std::filesystem::path staged(const std::string& name);
  // moves every staged file into the output folder (each rename is atomic)
  void commit();
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_, staging_;
  std::vector<std::string> files_;
  bool committed_ = false;
};

// writes text to path through a temporary file and a rename
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace elevsim
