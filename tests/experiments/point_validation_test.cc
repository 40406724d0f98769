// Every point's run config is checked before any run: unknown keys and bad values fail the
// sweep by name.
#include <gtest/gtest.h>

#include <string>

#include "experiments/sweep/grid.h"
#include "experiments/sweep/point_validation.h"
#include "experiments/sweep/sweep_spec.h"

namespace overtake::experiments {
namespace {

std::string ValidationError(const std::string& text) {
  const SweepSpec spec = ParseSweepSpec("base = \"experiments/configs/demo.toml\"\n" + text, "test.toml");
  try {
    ValidatePoints(spec, ExpandGrid(spec.grid));
  } catch (const SweepError& e) {
    return e.what();
  }
  return "";
}

TEST(PointValidation, AcceptsAValidGrid) {
  EXPECT_EQ(ValidationError("[grid]\n\"cav.mode\" = [\"single\", \"cooperative\", \"global\"]\n"
                            "\"traffic.flow\" = [2, 4]\n[set]\n\"sim.duration\" = 20\n"),
            "");
}

TEST(PointValidation, UnknownKeyIsNamed) {
  const std::string e = ValidationError("[grid]\n\"traffic.flw\" = [2, 4]\n");
  EXPECT_NE(e.find("traffic.flw"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("point flw=2"), std::string::npos) << e;
}

TEST(PointValidation, BadValueIsNamed) {
  const std::string e = ValidationError("[grid]\n\"cav.mode\" = [\"single\", \"telepathic\"]\n");
  EXPECT_NE(e.find("cav.mode"), std::string::npos) << e;
  EXPECT_NE(e.find("mode=telepathic"), std::string::npos) << e;
  const std::string e2 = ValidationError("[set]\n\"sim.duration\" = \"long\"\n");
  EXPECT_NE(e2.find("sim.duration"), std::string::npos) << e2;
}

TEST(PointValidation, CollidingIdsAreAnError) {
  const std::string e = ValidationError("[grid]\n\"traffic.scenario_name\" = [\"a b\", \"a_b\"]\n");
  EXPECT_NE(e.find("share the id"), std::string::npos) << e;
}

}  // namespace
}  // namespace overtake::experiments
