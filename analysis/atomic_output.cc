#include "analysis/atomic_output.h"

#include <unistd.h>

#include <fstream>
#include <system_error>

#include "common/input_error.h"

namespace elevsim {

namespace fs = std::filesystem;

OutputFolder::OutputFolder(fs::path dir) : dir_(std::move(dir)) {
  if (dir_.empty()) throw InputError::about_fields("{out}: the output folder name is empty");
  if (fs::exists(dir_) && !fs::is_directory(dir_))
    throw InputError::about_fields("{out} " + InputError::literal(dir_.string()) + ": exists and is not a folder");
  fs::path parent = fs::absolute(dir_).parent_path();
  if (!fs::exists(parent))
    throw InputError::about_fields("{out} " + InputError::literal(dir_.string()) + ": parent folder " +
                                   InputError::literal(parent.string()) + " does not exist");
  staging_ = parent / ("." + fs::absolute(dir_).filename().string() + ".partial-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec) || ec)
    throw InputError::about_fields("{out} " + InputError::literal(dir_.string()) + ": cannot write in " +
                                   InputError::literal(parent.string()) + " (" + InputError::literal(ec.message()) +
                                   ")");
}

OutputFolder::~OutputFolder() {
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

fs::path OutputFolder::staged(const std::string& name) {
  files_.push_back(name);
  return staging_ / name;
}

void OutputFolder::commit() {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec)
    throw InputError::about_fields("{out} " + InputError::literal(dir_.string()) + ": cannot create the folder (" +
                                   InputError::literal(ec.message()) + ")");
  for (const auto& f : files_)
    if (fs::exists(staging_ / f)) fs::rename(staging_ / f, dir_ / f);
  committed_ = true;
}

void write_file_atomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw InputError(path.string() + ": cannot write");
    out << text;
    if (!out.flush()) throw InputError(path.string() + ": write failed");
  }
  fs::rename(tmp, path);
}

}  // namespace elevsim
