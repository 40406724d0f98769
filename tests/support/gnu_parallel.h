// GNU parallel in tests: whether it is installed, and a state folder of the test's own.
// GNU parallel keeps caches in $PARALLEL_HOME (default ~/.parallel), shared by every process
// of the user: tmp/sshlogin/<host>/setpgrp_func is rewritten in place (no rename) by each
// run, and each run removes tmp/sshlogin/<host>/loadavg when it exits. So that two tests
// running GNU parallel at once (ctest -j2) share none of it, every test process points
// PARALLEL_HOME at its scratch folder before it starts GNU parallel.
#pragma once

#include <cstdlib>
#include <filesystem>

namespace overtake::test_support {

inline bool HasGnuParallel() { return std::system("command -v parallel > /dev/null 2>&1") == 0; }

// Sets PARALLEL_HOME=<scratch>/parallel-home for this process and its children.
inline void UseOwnParallelHome(const std::filesystem::path& scratch) {
  const std::filesystem::path home = scratch / "parallel-home";
  std::filesystem::create_directories(home);
  ::setenv("PARALLEL_HOME", home.c_str(), 1);
}

}  // namespace overtake::test_support
