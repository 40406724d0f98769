// Files for tests that run the `overtake` binary: a per-process scratch folder and a reader.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace overtake::test_support {

// <tmp>/<prefix>_<pid>, emptied and created on the first call; every later call returns that
// same folder (one scratch folder per test process).
inline std::filesystem::path ScratchFolder(const std::string& prefix) {
  static const std::filesystem::path root = [&] {
    std::filesystem::path p = std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(p);
    std::filesystem::create_directories(p);
    return p;
  }();
  return root;
}

// The whole file as text ("" when it cannot be read).
inline std::string ReadTextFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace overtake::test_support
