#include "analysis/atomic_output.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <system_error>

#include "analysis/interrupt_cleanup.h"
#include "common/input_error.h"

namespace elevsim {

namespace fs = std::filesystem;

namespace {

std::string named(const std::string& field, const fs::path& p) {
  return "{" + field + "} " + InputError::literal(p.string());
}

// the hidden sibling ".NAME<tag><pid>" of dir (built step by step: GCC 12 warns,
// -Wrestrict, on the one-line concatenation)
// a and b the same folder, or a one of b's parents
bool contains(const fs::path& a, const fs::path& b) {
  auto ia = a.begin(), ib = b.begin();
  for (; ia != a.end(); ++ia, ++ib)
    if (ib == b.end() || *ia != *ib) return false;
  return true;
}

}  // namespace

fs::path checked_output_path(const fs::path& path, const std::string& field, bool parent_must_exist) {
  if (path.empty()) throw InputError::about_fields("{" + field + "}: the output name is empty");
  fs::path p = path;
  while (!p.has_filename() && p.has_relative_path()) p = p.parent_path();  // "x/" is "x"
  std::error_code ec;
  const fs::path abs = fs::weakly_canonical(fs::absolute(p), ec);
  if (ec || abs == abs.root_path())
    throw InputError::about_fields(named(field, path) + ": is the file system's root, not an output");
  if (contains(abs, fs::weakly_canonical(fs::current_path(), ec)))
    throw InputError::about_fields(named(field, path) + ": is the working folder or one of its parents");
  if (const char* home = std::getenv("HOME"); home && *home && abs == fs::weakly_canonical(home, ec))
    throw InputError::about_fields(named(field, path) + ": is the home folder");
  const fs::path parent = abs.parent_path();
  if (parent_must_exist && !fs::is_directory(parent))
    throw InputError::about_fields(named(field, path) + ": parent folder " + InputError::literal(parent.string()) +
                                   " does not exist");
  return p;
}

void mark_results_folder(const fs::path& dir) { write_file_atomically(dir / kResultsMarker, "elevsim results\n"); }

void check_output_file(const fs::path& file, bool overwrite, const std::string& field, bool parent_must_exist) {
  const fs::path p = checked_output_path(file, field, parent_must_exist);
  std::error_code ec;
  if (fs::is_directory(p, ec)) throw InputError::about_fields(named(field, file) + ": is a folder, not a file");
  if (fs::exists(p, ec) && !overwrite)
    throw InputError::about_fields(named(field, file) + ": exists already; give another name, or --overwrite");
}

void check_output_folder_free(const fs::path& dir, bool overwrite, const std::string& field) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir)) throw InputError::about_fields(named(field, dir) + ": exists and is not a folder");
  if (fs::is_empty(dir, ec)) return;
  if (!overwrite)
    throw InputError::about_fields(named(field, dir) +
                                   ": holds files already; give another folder, or --overwrite to replace it");
  if (!fs::exists(dir / kResultsMarker))
    throw InputError::about_fields(named(field, dir) +
                                   ": holds files that are not this program's results; --overwrite replaces only a "
                                   "results folder (remove it yourself)");
}

OutputFolder::OutputFolder(fs::path dir, bool overwrite) : overwrite_(overwrite) {
  dir_ = checked_output_path(dir, "out");
  check_output_folder_free(dir_, overwrite, "out");
  const fs::path parent = fs::absolute(dir_).parent_path();
  staging_ = hidden_sibling(dir_, ".partial-");
  std::error_code ec;
  fs::remove_all(staging_, ec);
  register_for_cleanup(staging_);
  if (!fs::create_directory(staging_, ec) || ec) {
    unregister_for_cleanup(staging_);
    throw InputError::about_fields(named("out", dir_) + ": cannot write in " + InputError::literal(parent.string()) +
                                   " (" + InputError::literal(ec.message()) + ")");
  }
  mark_results_folder(staging_);
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
  unregister_for_cleanup(staging_);
}

fs::path OutputFolder::staged(const std::string& name) { return staging_ / name; }

void OutputFolder::commit() {
  check_output_folder_free(dir_, overwrite_, "out");  // something may have come there since the start
  const CleanupLock hold;  // an interrupt sees the folder staged or committed, never half-way
  std::error_code ec;
  fs::path aside;
  if (fs::exists(dir_)) {
    if (fs::is_empty(dir_)) {
      fs::remove(dir_, ec);
    } else {  // --overwrite: the old folder aside, removed once the new one is in place
      aside = hidden_sibling(dir_, ".old-");
      fs::remove_all(aside, ec);
      fs::rename(dir_, aside, ec);
      if (ec)
        throw InputError::about_fields(named("out", dir_) + ": cannot replace it (" +
                                       InputError::literal(ec.message()) + ")");
      register_for_cleanup(aside);
    }
  }
  fs::rename(staging_, dir_, ec);
  if (ec) {
    if (!aside.empty()) {
      std::error_code back;
      fs::rename(aside, dir_, back);
      unregister_for_cleanup(aside);
    }
    throw InputError::about_fields(named("out", dir_) + ": cannot create the folder (" +
                                   InputError::literal(ec.message()) + ")");
  }
  committed_ = true;
  unregister_for_cleanup(staging_);
  if (!aside.empty()) {
    unregister_for_cleanup(aside);
    fs::remove_all(aside, ec);
  }
}

fs::path hidden_sibling(const fs::path& target, const std::string& tag, const std::string& extension) {
  const fs::path abs = fs::absolute(target);
  std::string name = ".";  // built step by step: GCC 12 warns (-Wrestrict) on the one-line concatenation
  name += abs.filename().string();
  name += tag;
  name += std::to_string(::getpid());
  name += extension;
  return abs.parent_path() / name;
}

void write_file_atomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp-" + std::to_string(::getpid());
  const CleanupRegistration registered(tmp);  // an interrupt removes it; unregistered however this ends
  std::error_code ec;
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw InputError(path.string() + ": cannot write");
    out << text;
    if (!out.flush()) {
      out.close();
      fs::remove(tmp, ec);
      throw InputError(path.string() + ": write failed");
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw fs::filesystem_error("cannot move the written file into place", tmp, path, ec);
  }
}

}  // namespace elevsim
