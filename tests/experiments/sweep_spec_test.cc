// Sweep files: what they accept, and errors that name the key at fault.
#include <gtest/gtest.h>

#include <string>

#include "experiments/sweep/sweep_spec.h"

namespace overtake::experiments {
namespace {

SweepSpec Parse(const std::string& text) { return ParseSweepSpec(text, "test.toml"); }

std::string ErrorOf(const std::string& text) {
  try {
    Parse(text);
  } catch (const SweepError& e) {
    return e.what();
  }
  return "";
}

constexpr const char* kBase = "base = \"experiments/configs/demo.toml\"\n";

TEST(SweepSpec, ReadsGridAndSetInFileOrder) {
  const SweepSpec s = Parse(std::string(kBase) + R"(
[grid]
"traffic.flow" = [2, 4.5]
"cav.mode" = ["single", "global"]
"sim.seed" = [1]
[set]
"sim.duration" = 600
"traffic.scenario" = ["cav:ab:50:12"]
)");
  EXPECT_TRUE(s.base.is_absolute());
  ASSERT_EQ(s.grid.size(), 3u);
  EXPECT_EQ(s.grid[0].key, "traffic.flow");
  EXPECT_EQ(s.grid[0].values, (std::vector<std::string>{"2", "4.5"}));
  EXPECT_EQ(s.grid[1].key, "cav.mode");
  EXPECT_EQ(s.grid[1].values, (std::vector<std::string>{"\"single\"", "\"global\""}));
  EXPECT_EQ(s.grid[2].key, "sim.seed");
  ASSERT_EQ(s.fixed.size(), 2u);
  EXPECT_EQ(s.fixed[0].key, "sim.duration");
  EXPECT_EQ(s.fixed[0].value, "600");
  EXPECT_EQ(s.fixed[1].value, "[\"cav:ab:50:12\"]");
}

TEST(SweepSpec, NestedTablesGiveDottedKeys) {
  const SweepSpec s = Parse(std::string(kBase) + "[grid.traffic]\nflow = [2, 4]\n");
  ASSERT_EQ(s.grid.size(), 1u);
  EXPECT_EQ(s.grid[0].key, "traffic.flow");
}

TEST(SweepSpec, ErrorsNameTheKey) {
  EXPECT_NE(ErrorOf(std::string(kBase) + "grids = 1\n").find("grids: unknown key"), std::string::npos);
  EXPECT_NE(ErrorOf(std::string(kBase) + "[grid]\n\"traffic.flow\" = 4\n").find("grid.traffic.flow: expected an array"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string(kBase) + "[grid]\n\"traffic.flow\" = []\n").find("grid.traffic.flow"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string(kBase) + "[grid]\n\"sim.seed\" = [1, 1]\n").find("listed twice"), std::string::npos);
  EXPECT_NE(ErrorOf(std::string(kBase) + "[grid]\n\"sim.seed\" = [1]\n[set]\n\"sim.seed\" = 2\n").find("set.sim.seed"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[grid]\n\"sim.seed\" = [1]\n").find("base: missing"), std::string::npos);
  EXPECT_NE(ErrorOf("base = \"no/such/file.toml\"\n").find("base: no file"), std::string::npos);
  EXPECT_NE(ErrorOf("base = 3\n").find("base: expected a string"), std::string::npos);
  EXPECT_NE(ErrorOf("base = \n").find("test.toml:1"), std::string::npos);
}

}  // namespace
}  // namespace overtake::experiments
