// The public instance set data/instances/: every file is valid, paper-sized, and exactly
// what the generator makes from the seed and scene recorded in it.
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

const fs::path kDir = "data/instances";  // tests run in the source directory

std::map<std::string, SceneKind> Kinds() {
  std::map<std::string, SceneKind> out;
  for (SceneKind kind : {SceneKind::kTraffic, SceneKind::kInfeasible, SceneKind::kTwoLeaders, SceneKind::kDenseOncoming})
    out[std::string(test_support::ToString(kind))] = kind;
  return out;
}

TEST(DataSetTest, EveryInstanceIsValidPaperSizedAndReproducible) {
  ASSERT_TRUE(fs::is_directory(kDir)) << fs::absolute(kDir);
  std::set<fs::path> files;
  for (const auto& entry : fs::directory_iterator(kDir))
    if (entry.path().extension() == ".json") files.insert(entry.path());
  ASSERT_GE(files.size(), 120u);
  const auto kinds = Kinds();
  std::map<std::string, int> count;
  int zero_smooth = 0;
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const Instance in = ReadInstanceFile(file);
    EXPECT_EQ(in.horizon, 20);
    EXPECT_EQ(in.dt, 0.5);
    EXPECT_EQ(in.limits.v_max, 20.0);
    EXPECT_EQ(in.margins.nominal, 10.0);
    EXPECT_LE(in.vehicles.size(), 7u);
    zero_smooth += in.weights.smooth == 0.0;
    std::ifstream stream(file);
    const nlohmann::json json = nlohmann::json::parse(stream);
    const std::string scene = json.at("scene").get<std::string>();
    ASSERT_TRUE(kinds.count(scene)) << scene;
    ++count[scene];
    const Instance again = test_support::RandomInstance(
        json.at("seed").get<std::uint64_t>(), {.kind = kinds.at(scene), .weights = test_support::WeightChoice::kDataSet});
    EXPECT_EQ(SerializeInstance(in), SerializeInstance(again)) << "regenerate with generate_instances";
    if (scene == "infeasible") {
      EXPECT_GE(test_support::InfeasibilityWitness(in), 0);
    }
  }
  EXPECT_GE(count["infeasible"], 10);
  EXPECT_GE(count["two_leaders"] + count["dense_oncoming"], 10);
  EXPECT_GT(zero_smooth, static_cast<int>(files.size()) / 10);
}

}  // namespace
}  // namespace overtake::formulation
