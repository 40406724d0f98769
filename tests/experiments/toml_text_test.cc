// Sweep values as TOML text: strings quoted by toml++, numbers lossless and in one form, and
// the JSON form of sweep.json reading back to the same text.
#include <gtest/gtest.h>

#include <string>

#include "experiments/sweep/sweep_spec.h"
#include "experiments/sweep/toml_text.h"

namespace overtake::experiments {
namespace {

TEST(TomlText, StringsAreBasicStringsWithEscapes) {
  EXPECT_EQ(QuotedString("single"), "\"single\"");
  EXPECT_EQ(QuotedString("quote \" and \\ backslash"), "\"quote \\\" and \\\\ backslash\"");
  EXPECT_EQ(QuotedString("two\nlines"), "\"two\\nlines\"");
  EXPECT_EQ(QuotedString(std::string("bell\x07")), "\"bell\\u0007\"");
  EXPECT_EQ(QuotedString(""), "\"\"");
}

TEST(TomlText, DisplayTextUnquotesStringsOnly) {
  for (const std::string s : {"single", "quote \" and \\ backslash", "two\nlines", "it's", ""})
    EXPECT_EQ(DisplayText(QuotedString(s)), s);
  EXPECT_EQ(DisplayText("0.25"), "0.25");
  EXPECT_EQ(DisplayText("true"), "true");
  EXPECT_EQ(DisplayText("[\"cav:ab:50:12\"]"), "[\"cav:ab:50:12\"]");
}

TEST(TomlText, JsonFormReadsBackToTheSameText) {
  for (const std::string text : {"2", "-3", "0.25", "0.30000000000000004", "1e-07", "true", "false", "\"single\"",
                                 "\"a \\\"b\\\"\""}) {
    EXPECT_EQ(JsonToTomlText(TomlTextToJson(text)), text) << text;
  }
  EXPECT_TRUE(TomlTextToJson("2").is_number_integer());
  EXPECT_TRUE(TomlTextToJson("2.5").is_number_float());
  EXPECT_EQ(TomlTextToJson("\"single\""), "single");
  EXPECT_EQ(TomlTextToJson("[1, 2]"), "[1, 2]");  // no scalar: kept as its text
}

TEST(TomlText, SweepFileFloatsKeepTheirShortestForm) {
  const SweepSpec s = ParseSweepSpec(R"(base = "experiments/configs/demo.toml"
[grid]
"traffic.flow" = [2.0, 0.1, 1e-7, 123456789.0]
"cav.mode" = ["a \"quoted\" mode"]
)", "test.toml");
  EXPECT_EQ(s.grid[0].values, (std::vector<std::string>{"2", "0.1", "1e-07", "123456789"}));
  EXPECT_EQ(s.grid[1].values, (std::vector<std::string>{"\"a \\\"quoted\\\" mode\""}));
}

}  // namespace
}  // namespace overtake::experiments
