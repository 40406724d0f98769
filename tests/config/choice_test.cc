// The choice kind: names to enum values and back, errors naming the key and the options.
#include "config/choice.h"

#include <array>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace overtake::config {

enum class Fruit { kApple, kPear };

template <>
struct ChoiceNames<Fruit> {
  static constexpr std::array<ChoiceOption<Fruit>, 2> options{{
      {Fruit::kApple, "apple", "round"},
      {Fruit::kPear, "pear", "not round"},
  }};
};

namespace {

using ::testing::HasSubstr;

TEST(Choice, NamesRoundTrip) {
  EXPECT_EQ(ToString(Fruit::kPear), "pear");
  EXPECT_EQ(ParseChoice<Fruit>("apple", "basket.fruit"), Fruit::kApple);
  EXPECT_EQ(OptionList<Fruit>(), "apple | pear");
}

TEST(Choice, WrongNameNamesKeyAndOptions) {
  try {
    ParseChoice<Fruit>("plum", "basket.fruit");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("basket.fruit"));
    EXPECT_THAT(e.what(), HasSubstr("apple | pear"));
    EXPECT_THAT(e.what(), HasSubstr("\"plum\""));
  }
}

TEST(Choice, ErasedFieldReadsAndAssigns) {
  Fruit f = Fruit::kApple;
  const ErasedChoiceField field = ErasedChoice(&f);
  ASSERT_EQ(field.options.size(), 2u);
  EXPECT_EQ(field.options[1].name, "pear");
  field.Assign("pear", "k");
  EXPECT_EQ(f, Fruit::kPear);
  EXPECT_EQ(field.ValueText(), "pear");
  EXPECT_THROW(field.Assign("fig", "k"), ConfigError);
}

TEST(Choice, ReadChoiceUsesDefaultAndRecordsIt) {
  Config config = Config::FromString("[basket]\nfruit = \"pear\"\n", "test");
  EXPECT_EQ(ReadChoice(config, "basket.fruit", Fruit::kApple), Fruit::kPear);
  EXPECT_EQ(ReadChoice(config, "basket.other", Fruit::kApple), Fruit::kApple);
  EXPECT_THAT(config.ResolvedToml(), HasSubstr("other = "));
  EXPECT_THAT(config.ResolvedToml(), HasSubstr("apple"));
  Config bad = Config::FromString("[basket]\nfruit = \"fig\"\n", "test");
  EXPECT_THROW(ReadChoice(bad, "basket.fruit", Fruit::kApple), ConfigError);
}

}  // namespace
}  // namespace overtake::config
