// Config: TOML parsing, --set typing, unknown keys, the resolved configuration.
#include "config/config.h"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace overtake::config {
namespace {

using ::testing::HasSubstr;

std::string ErrorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

constexpr const char* kToml = R"(
name = "demo"
[sim]
seed = 7
duration_s = 120.5
gui = false
[solver]
backend = "bnb"
[solver.bnb]
time_limit_ms = 500
[experiment]
rates = [0.1, 0.2, 0.3]
modes = ["single", "cooperative"]
)";

TEST(ConfigTest, TypedReadsOfANestedFile) {
  Config c = Config::FromString(kToml, "demo.toml");
  EXPECT_EQ(c.String("name", ""), "demo");
  EXPECT_EQ(c.Integer("sim.seed", 0), 7);
  EXPECT_DOUBLE_EQ(c.Number("sim.duration_s", 0), 120.5);
  EXPECT_FALSE(c.Boolean("sim.gui", true));
  EXPECT_EQ(c.String("solver.backend", ""), "bnb");
  EXPECT_DOUBLE_EQ(c.Number("solver.bnb.time_limit_ms", 0), 500.0);  // an integer reads as a number
  EXPECT_EQ(c.NumberList("experiment.rates", {}), (std::vector<double>{0.1, 0.2, 0.3}));
  EXPECT_EQ(c.StringList("experiment.modes", {}), (std::vector<std::string>{"single", "cooperative"}));
  EXPECT_NO_THROW(c.RequireAllKnown());
}

TEST(ConfigTest, DefaultsApplyToAbsentKeys) {
  Config c;
  EXPECT_FALSE(c.Has("sim.seed"));
  EXPECT_EQ(c.Integer("sim.seed", 42), 42);
  EXPECT_DOUBLE_EQ(c.Number("sim.dt", 0.5), 0.5);
  EXPECT_TRUE(c.Boolean("sim.gui", true));
  EXPECT_EQ(c.String("solver.backend", "bnb"), "bnb");
  EXPECT_EQ(c.NumberList("x.list", {1.0}), std::vector<double>{1.0});
}

TEST(ConfigTest, SetIsTypedLikeTomlAndBareWordsAreStrings) {
  Config c;
  c.Set("a.int=3");
  c.Set("a.float=2.5");
  c.Set("a.exp=1e3");
  c.Set("a.bool=true");
  c.Set("a.bare=bnb");
  c.Set("a.quoted=\"42\"");
  c.Set("a.list=[1, 2.5]");
  c.Set("a.empty=");
  c.Set("a.equals=x=y");  // only the first '=' splits
  EXPECT_EQ(c.Integer("a.int", 0), 3);
  EXPECT_DOUBLE_EQ(c.Number("a.int", 0), 3.0);
  EXPECT_DOUBLE_EQ(c.Number("a.float", 0), 2.5);
  EXPECT_DOUBLE_EQ(c.Number("a.exp", 0), 1000.0);
  EXPECT_TRUE(c.Boolean("a.bool", false));
  EXPECT_EQ(c.String("a.bare", ""), "bnb");
  EXPECT_EQ(c.String("a.quoted", ""), "42");
  EXPECT_EQ(c.NumberList("a.list", {}), (std::vector<double>{1.0, 2.5}));
  EXPECT_EQ(c.String("a.empty", "default"), "");
  EXPECT_EQ(c.String("a.equals", ""), "x=y");
}

TEST(ConfigTest, SetOverridesTheFile) {
  Config c = Config::FromString(kToml, "demo.toml");
  c.Set("sim.seed=11");
  EXPECT_EQ(c.Integer("sim.seed", 0), 11);
}

TEST(ConfigTest, WrongTypesNameKeySourceAndValue) {
  Config c = Config::FromString(kToml, "demo.toml");
  c.Set("sim.steps=2.5");
  EXPECT_EQ(ErrorOf([&] { c.Integer("sim.steps", 0); }), "--set: sim.steps: expected an integer, got 2.5");
  EXPECT_EQ(ErrorOf([&] { c.Number("solver.backend", 0); }),
            "demo.toml: solver.backend: expected a number, got 'bnb'");
  EXPECT_EQ(ErrorOf([&] { c.Boolean("sim.seed", false); }), "demo.toml: sim.seed: expected true or false, got 7");
  EXPECT_EQ(ErrorOf([&] { c.String("sim.gui", ""); }), "demo.toml: sim.gui: expected a string, got false");
  EXPECT_THAT(ErrorOf([&] { c.NumberList("experiment.modes", {}); }), HasSubstr("expected an array of numbers"));
  EXPECT_THAT(ErrorOf([&] { c.StringList("experiment.rates", {}); }), HasSubstr("expected an array of strings"));
  EXPECT_THAT(ErrorOf([&] { c.NumberList("sim.seed", {}); }), HasSubstr("sim.seed: expected an array of numbers"));
}

TEST(ConfigTest, IntegerOutsideTheIntRangeIsRejected) {
  Config c;
  c.Set("sim.seed=99999999999");
  EXPECT_THAT(ErrorOf([&] { c.Integer("sim.seed", 0); }), HasSubstr("sim.seed: expected an integer"));
}

TEST(ConfigTest, UnknownKeyIsNamed) {
  Config c = Config::FromString(kToml, "demo.toml");
  c.Set("sim.sed=3");
  c.Integer("sim.seed", 0);
  c.Number("sim.duration_s", 0);
  c.Boolean("sim.gui", false);
  c.String("name", "");
  c.String("solver.backend", "");
  c.Subtree("solver.bnb");  // marks solver.bnb.* known
  c.NumberList("experiment.rates", {});
  c.StringList("experiment.modes", {});
  EXPECT_EQ(ErrorOf([&] { c.RequireAllKnown(); }), "--set: sim.sed: unknown key");
  Config file = Config::FromString("[sim]\ntypo = 1\n", "run.toml");
  EXPECT_EQ(ErrorOf([&] { file.RequireAllKnown(); }), "run.toml: sim.typo: unknown key");
}

TEST(ConfigTest, SubtreeGivesValueTextsWithStringsUnquoted) {
  Config c = Config::FromString("[solver.x]\na = 1.5\nb = \"text\"\nc = true\n[solver.y]\nd = 2\n", "f");
  const auto tree = c.Subtree("solver.x");
  EXPECT_EQ(tree, (std::map<std::string, std::string>{{"a", "1.5"}, {"b", "text"}, {"c", "true"}}));
}

TEST(ConfigTest, MalformedInput) {
  EXPECT_THAT(ErrorOf([] { Config::FromString("[sim\nseed = 1\n", "bad.toml"); }), HasSubstr("bad.toml:1:"));
  EXPECT_THAT(ErrorOf([] { Config::FromString("a = \n", "bad.toml"); }), HasSubstr("bad.toml:"));
  EXPECT_THAT(ErrorOf([] { Config().Set("novalue"); }), HasSubstr("expected key=value"));
  EXPECT_THAT(ErrorOf([] { Config().Set("=3"); }), HasSubstr("expected key=value"));
  EXPECT_EQ(ErrorOf([] { Config::FromFile("/nonexistent/x.toml"); }), "/nonexistent/x.toml: cannot open config file");
}

// Reads every key of kToml plus defaults. The resolved TOML, read back the same way, gives the
// same values; its text is a fixed point once values have passed through TOML once (a
// recorded "1e-06" comes back as the formatter's 17-digit 9.9999999999999995e-07).
std::string ReadAll(Config& c) {
  c.String("name", "");
  c.Integer("sim.seed", 0);
  c.Number("sim.duration_s", 0);
  c.Number("sim.dt", 0.1 + 0.2);  // a default with 17 significant digits
  c.Boolean("sim.gui", true);
  c.String("solver.backend", "");
  // As BackendFromConfig does: the backend's subtree, recorded with a default for "gap".
  const auto bnb = c.Subtree("solver.bnb");
  c.Record("solver.bnb.time_limit_ms", bnb.at("time_limit_ms"));
  c.Record("solver.bnb.gap", bnb.count("gap") ? bnb.at("gap") : "1e-06");
  c.NumberList("experiment.rates", {});
  c.StringList("experiment.modes", {});
  c.String("experiment.label", "quote \" and \\ backslash");
  c.RequireAllKnown();
  return c.ResolvedToml();
}

TEST(ConfigTest, ResolvedTomlRoundTrips) {
  Config first = Config::FromString(kToml, "demo.toml");
  first.Set("sim.seed=9");
  const std::string resolved = ReadAll(first);
  EXPECT_THAT(resolved, HasSubstr("[sim]\n"));
  EXPECT_THAT(resolved, HasSubstr("seed = 9\n"));
  Config second = Config::FromString(resolved, "resolved.toml");
  const std::string again = ReadAll(second);
  Config third = Config::FromString(again, "again.toml");
  EXPECT_EQ(ReadAll(third), again);
  EXPECT_EQ(second.Number("sim.dt", 0), 0.1 + 0.2);  // bit-exact
  EXPECT_EQ(second.String("experiment.label", ""), "quote \" and \\ backslash");
  EXPECT_EQ(second.Number("solver.bnb.gap", 0), 1e-6);
  EXPECT_EQ(second.NumberList("experiment.rates", {}), (std::vector<double>{0.1, 0.2, 0.3}));
  EXPECT_EQ(second.Integer("sim.seed", 0), 9);
}

TEST(ConfigTest, FromFile) {
  const auto path = std::filesystem::temp_directory_path() / "overtake-config-test.toml";
  std::ofstream(path) << kToml;
  Config c = Config::FromFile(path);
  EXPECT_EQ(c.Integer("sim.seed", 0), 7);
  c.Set("sim.bad=1");
  EXPECT_EQ(ErrorOf([&] { c.Number("sim.duration_s", 0); c.RequireAllKnown(); }).find(path.string()), 0u);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace overtake::config
