// A run started by `overtake sweep` dies with the process that started it. The sweep sets
// OVERTAKE_EXIT_WITH_PARENT=1 in its runs' environment (experiments/sweep/process.h,
// kExitWithParentEnv), directly or through GNU parallel; such a process asks Linux for SIGKILL
// when its parent dies (prctl PR_SET_PDEATHSIG, kept across the exec into overtake-simulate).
// So a sweep killed with SIGKILL leaves no run behind that would go on writing into a point
// folder its rerun uses.
#pragma once

#include <sys/prctl.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <string_view>

#include "cli/exit_codes.h"

namespace overtake::cli {

inline void ExitWithParentIfAsked() {
  const char* value = std::getenv("OVERTAKE_EXIT_WITH_PARENT");
  if (value == nullptr || std::string_view(value) != "1") return;
  const pid_t parent = ::getppid();
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) std::_Exit(kExitFailed);  // the parent died before prctl took effect
}

}  // namespace overtake::cli
