// A sweep file: a base run config, a grid of values per config key (their Cartesian
// product is the set of runs) and fixed overrides for every run. Values are kept as TOML
// text, exactly what `overtake simulate --set key=<text>` takes.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace overtake::experiments {

class SweepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One grid axis: a run-config key and the values it takes, in file order.
struct GridAxis {
  std::string key;                  // e.g. "traffic.flow"
  std::vector<std::string> values;  // TOML text: 2, 0.25, "single", true
};

// One `key = value` override.
struct Assignment {
  std::string key;
  std::string value;  // TOML text
};

struct SweepSpec {
  std::filesystem::path source;       // the sweep file (for messages)
  std::filesystem::path base;         // the base run config, absolute
  std::vector<GridAxis> grid;         // in file order; the first axis varies slowest
  std::vector<Assignment> fixed;      // the [set] table, in file order
};

// Reads a sweep file. Keys: `base` (string, path relative to the sweep file or else to the
// current directory), `[grid]` (key = non-empty array of numbers, booleans or strings),
// `[set]` (key = any value). Keys inside [grid]/[set] may be quoted ("traffic.flow") or
// nested tables ([grid.traffic] flow = ...). Throws SweepError naming the key at fault.
SweepSpec ReadSweepSpec(const std::filesystem::path& path);
SweepSpec ParseSweepSpec(const std::string& toml_text, const std::filesystem::path& source);

}  // namespace overtake::experiments
