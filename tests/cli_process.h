#pragma once
// The elevsim command as a test starts it: one child process, its exit status
// and everything it printed (stdout and stderr), and scratch folders of this
// test process's own (ctest runs the tests of one file side by side, each in a
// process of its own), under tests/scratch.h's folder, removed when the
// process ends.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/scratch.h"

namespace elevsim::cli {

struct Result {
  int status;          // the exit status, -1 when the process did not exit (a signal)
  std::string output;  // stdout and stderr as they came
};

// `elevsim ARGS` (ARGS as a shell would split them)
inline Result run(const std::string& args) {
  const std::string cmd = std::string(ELEVSIM_BIN) + " " + args + " 2>&1";
  Result r{0, ""};
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {-1, "popen failed: " + cmd};
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p)) r.output.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

inline const std::filesystem::path& scratch_root() {
  static const std::filesystem::path root = [] {
    const auto r = elevsim::test::scratch_root() / "cli";
    std::filesystem::create_directories(r);
    return r;
  }();
  return root;
}

// an empty path NAME under this process's scratch folder (removed if it exists)
inline std::filesystem::path scratch(const std::string& name) {
  const auto p = scratch_root() / name;
  std::filesystem::remove_all(p);
  return p;
}

// `elevsim ARGS` refused as a usage or input error: exit status 2, a message
// holding `fragment`, and nothing at `out` nor a staging folder of it beside it
inline void expect_usage_error(const std::string& args, const std::string& fragment, const std::filesystem::path& out) {
  const Result r = run(args);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(fragment), std::string::npos) << args << "\n" << r.output;
  EXPECT_FALSE(std::filesystem::exists(out)) << "partial output for " << args;
  for (const auto& entry : std::filesystem::directory_iterator(out.parent_path()))  // no staging folder left behind
    EXPECT_EQ(entry.path().filename().string().find("." + out.filename().string() + ".partial-"), std::string::npos)
        << entry.path();
}

// a whole file as bytes ("" when it cannot be read)
inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace elevsim::cli
