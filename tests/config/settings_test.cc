// SettingField: typed assignment from text, its errors, and ApplySettings.
#include "solvers/settings.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace overtake::solvers {
namespace {

using ::testing::HasSubstr;

struct Demo {
  double gap = 1e-6;
  int max_nodes = 1000;
  bool warm_start = true;
  std::vector<SettingField> Fields() {
    return {{"gap", "relative gap", &gap}, {"max_nodes", "node limit", &max_nodes},
            {"warm_start", "reuse the previous plan", &warm_start}};
  }
};

std::string ErrorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const SettingsError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SettingsTest, AssignParsesEachType) {
  Demo d;
  const auto f = d.Fields();
  f[0].Assign("0.25", "k");
  f[1].Assign("-3", "k");
  f[2].Assign("false", "k");
  EXPECT_EQ(d.gap, 0.25);
  EXPECT_EQ(d.max_nodes, -3);
  EXPECT_FALSE(d.warm_start);
  f[0].Assign("1e3", "k");
  EXPECT_EQ(d.gap, 1000.0);
  f[0].Assign("7", "k");  // an integer is a number
  EXPECT_EQ(d.gap, 7.0);
  EXPECT_EQ(f[0].TypeName(), "number");
  EXPECT_EQ(f[1].TypeName(), "integer");
  EXPECT_EQ(f[2].TypeName(), "boolean");
}

TEST(SettingsTest, AssignErrorsNameTheKeyAndKeepTheValue) {
  Demo d;
  const auto f = d.Fields();
  EXPECT_EQ(ErrorOf([&] { f[0].Assign("abc", "solver.bnb.gap"); }), "solver.bnb.gap: expected a number, got \"abc\"");
  EXPECT_EQ(ErrorOf([&] { f[0].Assign("", "g"); }), "g: expected a number, got \"\"");
  EXPECT_EQ(ErrorOf([&] { f[0].Assign("1.5x", "g"); }), "g: expected a number, got \"1.5x\"");
  EXPECT_EQ(ErrorOf([&] { f[0].Assign("nan", "g"); }), "g: expected a number, got \"nan\"");
  EXPECT_EQ(ErrorOf([&] { f[1].Assign("1.5", "n"); }), "n: expected an integer, got \"1.5\"");
  EXPECT_EQ(ErrorOf([&] { f[1].Assign("99999999999", "n"); }), "n: expected an integer, got \"99999999999\"");
  EXPECT_EQ(ErrorOf([&] { f[1].Assign(" 5", "n"); }), "n: expected an integer, got \" 5\"");
  EXPECT_EQ(ErrorOf([&] { f[2].Assign("yes", "w"); }), "w: expected true or false, got \"yes\"");
  EXPECT_EQ(ErrorOf([&] { f[2].Assign("1", "w"); }), "w: expected true or false, got \"1\"");
  EXPECT_EQ(d.gap, 1e-6);  // a rejected value leaves the field alone
  EXPECT_EQ(d.max_nodes, 1000);
  EXPECT_TRUE(d.warm_start);
}

TEST(SettingsTest, ValueTextRoundTripsThroughAssign) {
  Demo d;
  const auto f = d.Fields();
  for (double x : {1e-6, 0.1, 1.0 / 3.0, 123456.789012345, 500.0, -2.5e-300}) {
    d.gap = x;
    const std::string text = f[0].ValueText();
    d.gap = 0.0;
    f[0].Assign(text, "gap");
    EXPECT_EQ(d.gap, x) << text;
  }
  d.gap = 500.0;
  EXPECT_EQ(f[0].ValueText(), "500");
  EXPECT_EQ(f[1].ValueText(), "1000");
  EXPECT_EQ(f[2].ValueText(), "true");
}

TEST(SettingsTest, ApplySettings) {
  Demo d;
  ApplySettings(d.Fields(), {{"gap", "0.01"}, {"max_nodes", "5"}}, "solver.bnb.");
  EXPECT_EQ(d.gap, 0.01);
  EXPECT_EQ(d.max_nodes, 5);
  EXPECT_EQ(ErrorOf([&] { ApplySettings(d.Fields(), {{"gpa", "1"}}, "solver.bnb."); }),
            "solver.bnb.gpa: unknown setting (known: gap, max_nodes, warm_start)");
  EXPECT_EQ(ErrorOf([&] { ApplySettings(d.Fields(), {{"max_nodes", "many"}}, "solver.bnb."); }),
            "solver.bnb.max_nodes: expected an integer, got \"many\"");
}

TEST(SettingsTest, CommonSettingsDefault) { EXPECT_EQ(CommonSettings{}.time_limit_ms, 500.0); }

}  // namespace
}  // namespace overtake::solvers
