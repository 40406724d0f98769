// Fuzzes the sweep file (experiments/sweep/sweep_spec.h) and what `overtake sweep` does with it
// before any run: grid expansion, ids, per-point overrides and the in-process validation of
// every point's run config (experiments/sweep/grid.h, point_validation.h).
// The sweep file is read as if it lay in experiments/sweeps/, so `base = "../configs/demo.toml"`
// resolves as in the repository's own sweeps.
// Properties: every reject is a SweepError; an accepted grid expands to Π_k |values_k| points,
// each with a non-empty id and one value per axis.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "experiments/sweep/grid.h"
#include "experiments/sweep/point_validation.h"
#include "experiments/sweep/sweep_spec.h"
#include "fuzz/fuzz_check.h"

namespace {

namespace ex = overtake::experiments;
using overtake::fuzz::Fail;
using overtake::fuzz::Require;

const std::filesystem::path kSweepDir = OVERTAKE_SOURCE_DIR "/experiments/sweeps";
const std::filesystem::path kConfigDir = OVERTAKE_SOURCE_DIR "/experiments/configs";
constexpr std::size_t kMaxPoints = 64;  // larger grids are valid but too slow to expand per input

// Product of the axis sizes, or kMaxPoints + 1 when larger.
std::size_t PointCount(const std::vector<ex::GridAxis>& grid) {
  std::size_t n = 1;
  for (const ex::GridAxis& axis : grid) {
    n *= axis.values.size();
    if (n > kMaxPoints) return kMaxPoints + 1;
  }
  return n;
}

void CheckPoints(const ex::SweepSpec& spec, const std::vector<ex::SweepPoint>& points) {
  Require(points.size() == PointCount(spec.grid), "ExpandGrid gave a wrong number of points");
  Require(ex::AxisLabels(spec.grid).size() == spec.grid.size(), "AxisLabels: one label per axis");
  for (const ex::SweepPoint& point : points) {
    Require(!point.id.empty(), "a point with an empty id");
    Require(point.values.size() == spec.grid.size(), "point " + point.id + ": not one value per axis");
    Require(ex::PointOverrides(spec, point).size() == spec.fixed.size() + spec.grid.size(),
            "point " + point.id + ": overrides are not [set] then grid");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const ex::SweepSpec spec = ex::ParseSweepSpec(text, kSweepDir / "fuzz.toml");
    if (PointCount(spec.grid) > kMaxPoints) return 0;
    const std::vector<ex::SweepPoint> points = ex::ExpandGrid(spec.grid);
    CheckPoints(spec, points);
    // Only the repository's own configs as a base: another path could be /dev/stdin.
    if (spec.base.parent_path() == kConfigDir) ex::ValidatePoints(spec, points);
  } catch (const ex::SweepError&) {
    return 0;  // a clean reject
  } catch (const std::exception& e) {
    Fail(std::string("reject by a foreign exception: ") + e.what());
  }
  return 0;
}
