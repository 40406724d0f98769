// The public instance sets data/instances/ and data/dense/random/: every file is valid,
// paper-sized, and exactly what the generator makes from the seed and scene recorded in it.
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "formulation/instance_io.h"
#include "tests/support/infeasibility.h"
#include "tests/support/random_instance.h"

namespace overtake::formulation {
namespace {

namespace fs = std::filesystem;
using test_support::SceneKind;

// Tests run in the source directory.
const fs::path kDir = "data/instances";
const fs::path kDenseDir = "data/dense/random";

std::map<std::string, SceneKind> Kinds() {
  std::map<std::string, SceneKind> out;
  for (SceneKind kind : {SceneKind::kTraffic, SceneKind::kInfeasible, SceneKind::kTwoLeaders, SceneKind::kDenseOncoming,
                         SceneKind::kDensePlatoons})
    out[std::string(test_support::ToString(kind))] = kind;
  return out;
}

// Checks every file of `dir` (at least `min_files`) and counts them by scene.
std::map<std::string, int> CheckSet(const fs::path& dir, std::size_t min_files, int* zero_smooth) {
  std::map<std::string, int> count;
  if (!fs::is_directory(dir)) {
    ADD_FAILURE() << fs::absolute(dir) << " is not a folder";
    return count;
  }
  std::set<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".json") files.insert(entry.path());
  EXPECT_GE(files.size(), min_files) << dir;
  const auto kinds = Kinds();
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const Instance in = ReadInstanceFile(file);
    EXPECT_EQ(in.horizon, 20);
    EXPECT_EQ(in.dt, 0.5);
    EXPECT_EQ(in.limits.v_max, 20.0);
    EXPECT_EQ(in.margins.nominal, 10.0);
    EXPECT_LE(in.vehicles.size(), 7u);
    *zero_smooth += in.weights.smooth == 0.0;
    std::ifstream stream(file);
    const nlohmann::json json = nlohmann::json::parse(stream);
    const std::string scene = json.at("scene").get<std::string>();
    if (!kinds.count(scene)) {
      ADD_FAILURE() << "unknown scene " << scene;
      continue;
    }
    ++count[scene];
    const Instance again = test_support::RandomInstance(
        json.at("seed").get<std::uint64_t>(), {.kind = kinds.at(scene), .weights = test_support::WeightChoice::kDataSet});
    EXPECT_EQ(SerializeInstance(in), SerializeInstance(again)) << "regenerate with generate_instances";
    if (scene == "infeasible") {
      EXPECT_GE(test_support::InfeasibilityWitness(in), 0);
    }
  }
  return count;
}

TEST(DataSetTest, EveryInstanceIsValidPaperSizedAndReproducible) {
  int zero_smooth = 0;
  std::map<std::string, int> count = CheckSet(kDir, 120, &zero_smooth);
  EXPECT_GE(count["infeasible"], 10);
  EXPECT_GE(count["two_leaders"] + count["dense_oncoming"], 10);
  int files = 0;
  for (const auto& [scene, n] : count) files += n;
  EXPECT_GT(zero_smooth, files / 10);
}

TEST(DataSetTest, TheDenseSetHasSevenVehiclesInPlatoonsEverywhere) {
  int zero_smooth = 0;
  const std::map<std::string, int> count = CheckSet(kDenseDir, 60, &zero_smooth);
  EXPECT_EQ(count, (std::map<std::string, int>{{"dense_platoons", 60}}));
  for (const auto& entry : fs::directory_iterator(kDenseDir)) {
    const Instance in = ReadInstanceFile(entry.path());
    EXPECT_EQ(in.vehicles.size(), 7u) << entry.path();
  }
}

}  // namespace
}  // namespace overtake::formulation
