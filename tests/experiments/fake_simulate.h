// A stand-in for `overtake simulate` in the executor tests (no SUMO, milliseconds): a shell
// script that prints its argv on stderr, one word per line ($0 first), and writes
// OUT/metrics.json for `--out OUT`, unless one of its --set values is `fake.exit=N` (N > 0):
// then it exits with N and writes nothing.
#pragma once

#include <sys/stat.h>

#include <filesystem>
#include <fstream>

namespace overtake::test_support {

inline std::filesystem::path WriteFakeSimulate(const std::filesystem::path& dir) {
  const std::filesystem::path script = dir / "fake-overtake";
  std::ofstream(script) << R"(#!/bin/sh
printf '%s\n' "$0" "$@" >&2
out=""
code=0
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift ;;
    --set) case "$2" in fake.exit=*) code=${2#fake.exit=} ;; esac; shift ;;
  esac
  shift
done
[ "$code" -eq 0 ] || exit "$code"
printf '{"format": "overtake-metrics/1"}\n' > "$out/metrics.json"
)";
  ::chmod(script.c_str(), 0755);
  return script;
}

}  // namespace overtake::test_support
