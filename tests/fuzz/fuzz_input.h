#pragma once
// The fuzz input as the parsers meet it: most take a path, so the bytes go to
// one temporary file per process, rewritten for each input and removed at exit.

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace elevsim::fuzz {

inline std::string write_input(const uint8_t* data, size_t size, const std::string& ext) {
  struct File {
    std::filesystem::path path;
    ~File() {
      std::error_code ec;
      std::filesystem::remove(path, ec);
    }
  };
  static const File file{std::filesystem::temp_directory_path() / ("elevsim-fuzz-" + std::to_string(getpid()) + ext)};
  std::ofstream(file.path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), size);
  return file.path.string();
}

inline std::string text(const uint8_t* data, size_t size) { return {reinterpret_cast<const char*>(data), size}; }

}  // namespace elevsim::fuzz
