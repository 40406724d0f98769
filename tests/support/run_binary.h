// Runs the `overtake` binary from a test: its exit code, stdout and stderr.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/support/temp_files.h"

namespace overtake::test_support {

struct BinaryRun {
  int exit_code = -1;  // -1: killed by a signal
  std::string out;
  std::string err;
};

// `OVERTAKE_BINARY args` through /bin/sh (args is shell text: quote paths), with stdout and
// stderr captured in files under `scratch` named after `name`. `env` is prepended as shell
// text, e.g. "PATH=/nonexistent".
inline BinaryRun RunOvertake(const std::filesystem::path& scratch, const std::string& name, const std::string& args,
                             const std::string& env = "") {
  const std::filesystem::path out = scratch / (name + ".out");
  const std::filesystem::path err = scratch / (name + ".err");
  const std::string cmd = env + (env.empty() ? "" : " ") + "'" + std::string(OVERTAKE_BINARY) + "' " + args + " > '" +
                          out.string() + "' 2> '" + err.string() + "'";
  const int rc = std::system(cmd.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, ReadTextFile(out), ReadTextFile(err)};
}

}  // namespace overtake::test_support
