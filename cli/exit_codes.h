// The exit codes of every `overtake` command, CLI11's own parse errors included (main.cc
// maps them to kExitUsage). The table is in the README ("Exit codes").
#pragma once

namespace overtake::cli {

inline constexpr int kExitOk = 0;      // everything asked for was done
inline constexpr int kExitFailed = 1;  // some instance, run or sweep point failed; the others' results are written
inline constexpr int kExitUsage = 2;   // usage or config error: bad flag, missing or invalid file, unknown key

}  // namespace overtake::cli
