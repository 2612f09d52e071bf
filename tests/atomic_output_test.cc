// Results written folder by folder: an output folder appears whole or not at
// all, an existing one is refused unless it is replaced on purpose, and bad
// output paths are refused before any work.
#include "analysis/atomic_output.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "common/input_error.h"
#include "tests/scratch.h"

namespace elevsim {
namespace {

namespace fs = std::filesystem;

// a folder of the test's own, removed pass or fail
struct Scratch {
  fs::path dir;
  Scratch() {
    dir = elevsim::test::scratch_root() / ("elevsim_atomic_" + std::to_string(::getpid()) + "_" +
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// what a folder holds, names only (the staging of this process included)
std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// a results folder committed with one file, old.json ("old\n")
fs::path committed_folder(const fs::path& out) {
  OutputFolder f(out);
  write_file_atomically(f.staged("old.json"), "old\n");
  f.commit();
  return out;
}

TEST(OutputFolder, AppearsWholeAtTheCommitAndNotBefore) {
  Scratch s;
  const fs::path out = s.dir / "results";
  {
    OutputFolder f(out);
    write_file_atomically(f.staged("a.json"), "{}\n");
    write_file_atomically(f.staged("b.csv"), "x\n1\n");
    EXPECT_FALSE(fs::exists(out));  // nothing at --out while the command works
    f.commit();
  }
  EXPECT_EQ(slurp(out / "a.json"), "{}\n");
  EXPECT_EQ(slurp(out / "b.csv"), "x\n1\n");
  EXPECT_TRUE(fs::exists(out / kResultsMarker));
  EXPECT_EQ(listing(s.dir), std::vector<std::string>{"results"});  // no staging left beside it
}

TEST(OutputFolder, AFailedCommandLeavesNothing) {
  Scratch s;
  {
    OutputFolder f(s.dir / "results");
    write_file_atomically(f.staged("a.json"), "{}\n");
  }  // no commit: the command failed
  EXPECT_TRUE(listing(s.dir).empty());
}

TEST(OutputFolder, AFolderWithFilesIsRefusedUnlessReplacedOnPurpose) {
  Scratch s;
  const fs::path out = committed_folder(s.dir / "results");
  try {
    OutputFolder again(out);
    FAIL() << "a folder holding results was taken";
  } catch (const InputError& e) {
    EXPECT_NE(e.field_text().find("{out}"), std::string::npos) << e.field_text();
    EXPECT_NE(std::string(e.what()).find("holds files already"), std::string::npos) << e.what();
  }
  {
    OutputFolder replace(out, true);
    write_file_atomically(replace.staged("new.json"), "new\n");
    EXPECT_EQ(slurp(out / "old.json"), "old\n");  // still the old results until the commit
    replace.commit();
  }
  EXPECT_FALSE(fs::exists(out / "old.json"));  // replaced whole, not mixed
  EXPECT_EQ(slurp(out / "new.json"), "new\n");
  EXPECT_EQ(listing(s.dir), std::vector<std::string>{"results"});
}

TEST(OutputFolder, OverwriteReplacesOnlyAResultsFolder) {
  Scratch s;
  const fs::path mine = s.dir / "sources";
  fs::create_directories(mine);
  std::ofstream(mine / "notes.txt") << "keep me\n";
  EXPECT_THROW(OutputFolder(mine, true), InputError);
  EXPECT_EQ(slurp(mine / "notes.txt"), "keep me\n");
  fs::create_directories(s.dir / "empty");
  EXPECT_NO_THROW(OutputFolder(s.dir / "empty"));  // an empty folder is free
}

TEST(OutputFolder, ACommitThatFailsHalfWayLeavesTheOldFolderAndNoNewOne) {
  Scratch s;
  const fs::path out = committed_folder(s.dir / "results");
  {
    OutputFolder f(out, true);
    write_file_atomically(f.staged("new.json"), "new\n");
    // the staging taken away under the command: the rename into place fails
    for (const auto& name : listing(s.dir))
      if (name.find(".partial-") != std::string::npos) fs::remove_all(s.dir / name);
    EXPECT_THROW(f.commit(), InputError);
  }
  EXPECT_EQ(slurp(out / "old.json"), "old\n");  // put back
  EXPECT_EQ(listing(s.dir), std::vector<std::string>{"results"});
  {  // a new folder whose commit fails: no --out at all
    OutputFolder f(s.dir / "fresh");
    write_file_atomically(f.staged("new.json"), "new\n");
    for (const auto& name : listing(s.dir))
      if (name.find(".partial-") != std::string::npos) fs::remove_all(s.dir / name);
    EXPECT_THROW(f.commit(), InputError);
  }
  EXPECT_FALSE(fs::exists(s.dir / "fresh"));
  EXPECT_EQ(listing(s.dir), std::vector<std::string>{"results"});
}

TEST(OutputFolder, PathsThatCannotBeAnOutputAreRefusedBeforeAnyWork) {
  Scratch s;
  auto refused = [](const fs::path& p) {
    try {
      checked_output_path(p, "out");
    } catch (const InputError& e) {
      return e.field_text().find("{out}") != std::string::npos;
    }
    return false;
  };
  EXPECT_TRUE(refused("/"));
  EXPECT_TRUE(refused("."));
  EXPECT_TRUE(refused(fs::current_path().parent_path()));
  EXPECT_TRUE(refused(s.dir / "no" / "such" / "parent"));
  EXPECT_TRUE(refused(""));
  EXPECT_EQ(checked_output_path(s.dir / "x/", "out"), s.dir / "x");  // a trailing slash is fine
  std::ofstream(s.dir / "file") << "x";
  EXPECT_THROW(OutputFolder(s.dir / "file"), InputError);
  EXPECT_THROW(check_output_file(s.dir / "file", false, "out"), InputError);  // exists
  EXPECT_NO_THROW(check_output_file(s.dir / "file", true, "out"));
  EXPECT_THROW(check_output_file(s.dir, true, "out"), InputError);  // a folder, not a file
}

}  // namespace
}  // namespace elevsim
