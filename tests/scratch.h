#pragma once
// The files a test process writes: all under one folder of its own in the
// system's temporary folder, removed when the process ends, pass or fail (a
// failing test's files are kept only with ELEVSIM_KEEP_TEST_FILES=1).

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

namespace elevsim::test {

inline const std::filesystem::path& scratch_root() {
  struct Root {
    std::filesystem::path path;
    Root() : path(std::filesystem::temp_directory_path() / ("elevsim_test_" + std::to_string(::getpid()))) {
      std::filesystem::create_directories(path);
    }
    ~Root() {
      const char* keep = std::getenv("ELEVSIM_KEEP_TEST_FILES");
      if (keep && std::string(keep) == "1") return;
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Root root;
  return root.path;
}

}  // namespace elevsim::test
