// What every fuzz target reports when a property fails: a one-line reason on stderr, then
// abort(), which libFuzzer records as a crash and saves the input for (fuzz/README.md).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace overtake::fuzz {

[[noreturn]] inline void Fail(const std::string& why) {
  std::fprintf(stderr, "fuzz property failed: %s\n", why.c_str());
  std::abort();
}

inline void Require(bool holds, const std::string& why) {
  if (!holds) Fail(why);
}

}  // namespace overtake::fuzz
