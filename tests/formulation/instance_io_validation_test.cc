// Every way an instance is rejected, each error naming the field and what was expected.
#include <cmath>
#include <limits>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "formulation/instance_io.h"
#include "tests/support/scenes.h"

namespace overtake::formulation {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::StartsWith;

// H = 20 with own.follow, own.lead1 (own lane) and onc.1 (oncoming): vehicles[0..2].
json Valid() { return InstanceToJson(test_support::SqueezedMidOvertake()); }

// "/vehicles/2/s" -> "vehicles[2].s", the field name the errors use.
std::string FieldName(const std::string& pointer) {
  std::string name;
  std::size_t start = 1;
  while (start <= pointer.size()) {
    const std::size_t end = std::min(pointer.find('/', start), pointer.size());
    const std::string token = pointer.substr(start, end - start);
    const bool index = !token.empty() && token.find_first_not_of("0123456789") == std::string::npos;
    name += index ? "[" + token + "]" : (name.empty() ? "" : ".") + token;
    start = end + 1;
  }
  return name;
}

std::string Rejection(const json& value) {
  try {
    InstanceFromJson(value);
  } catch (const InstanceError& e) {
    return e.what();
  }
  return "accepted";
}

std::string RejectionOfText(const std::string& text) {
  try {
    ParseInstance(text);
  } catch (const InstanceError& e) {
    return e.what();
  }
  return "accepted";
}

std::string Rejection(const Instance& in) {
  try {
    ValidateInstance(in);
  } catch (const InstanceError& e) {
    return e.what();
  }
  return "accepted";
}

json With(const std::string& pointer, const json& value) {
  json j = Valid();
  j[json::json_pointer(pointer)] = value;
  return j;
}

const char* const kRequiredFields[] = {
    "/format", "/horizon", "/dt", "/limits", "/limits/v_max", "/limits/a_max", "/limits/a_min",
    "/weights", "/weights/speed", "/weights/lane", "/weights/smooth", "/margins", "/margins/nominal",
    "/margins/velocity", "/margins/accel", "/margins/lane", "/ego", "/ego/s", "/ego/v", "/ego/lane",
    "/ego/length", "/vehicles", "/vehicles/1/lane", "/vehicles/1/length", "/vehicles/1/s", "/vehicles/1/v"};

TEST(InstanceValidationTest, TheValidBaseIsAccepted) {
  EXPECT_EQ(Rejection(Valid()), "accepted");
  EXPECT_EQ(FieldName("/vehicles/2/s"), "vehicles[2].s");
}

TEST(InstanceValidationTest, MissingField) {
  for (const std::string pointer : kRequiredFields) {
    json j = Valid();
    const json::json_pointer ptr(pointer);
    j[ptr.parent_pointer()].erase(ptr.back());
    EXPECT_EQ(Rejection(j), FieldName(pointer) + ": expected a value, got nothing (missing)");
  }
}

TEST(InstanceValidationTest, WrongType) {
  EXPECT_EQ(Rejection(With("/format", 1)), "format: expected a string, got an integer");
  EXPECT_EQ(Rejection(With("/horizon", "20")), "horizon: expected an integer, got a string");
  EXPECT_EQ(Rejection(With("/horizon", 20.5)), "horizon: expected an integer, got a number");
  EXPECT_EQ(Rejection(With("/dt", "0.5")), "dt: expected a number, got a string");
  EXPECT_EQ(Rejection(With("/limits", 3)), "limits: expected an object, got an integer");
  EXPECT_EQ(Rejection(With("/weights/lane", nullptr)), "weights.lane: expected a number, got null");
  EXPECT_EQ(Rejection(With("/margins", json::array())), "margins: expected an object, got an array of 0");
  EXPECT_EQ(Rejection(With("/ego/lane", true)), "ego.lane: expected an integer, got a boolean");
  EXPECT_EQ(Rejection(With("/ego/v", json::object())), "ego.v: expected a number, got an object");
  EXPECT_EQ(Rejection(With("/vehicles", json::object())),
            "vehicles: expected an array of vehicle objects, got an object");
  EXPECT_EQ(Rejection(With("/vehicles/0", 5)), "vehicles[0]: expected an object, got an integer");
  EXPECT_EQ(Rejection(With("/vehicles/0/id", 3.5)), "vehicles[0].id: expected a string, got a number");
  EXPECT_EQ(Rejection(With("/vehicles/1/s", "abc")), "vehicles[1].s: expected an array of numbers, got a string");
  EXPECT_EQ(Rejection(With("/vehicles/1/s/2", nullptr)), "vehicles[1].s[2]: expected a number, got null");
  EXPECT_EQ(Rejection(With("/vehicles/2/v/20", "9")), "vehicles[2].v[20]: expected a number, got a string");
}

TEST(InstanceValidationTest, WrongArrayLength) {
  json j = Valid();
  j["vehicles"][2]["s"].erase(20);
  EXPECT_EQ(Rejection(j), "vehicles[2].s: expected 21 numbers (horizon + 1), got 20");
  j = Valid();
  j["vehicles"][0]["v"].push_back(1.0);
  EXPECT_EQ(Rejection(j), "vehicles[0].v: expected 21 numbers (horizon + 1), got 22");
  EXPECT_EQ(Rejection(With("/vehicles/1/s", json::array())),
            "vehicles[1].s: expected 21 numbers (horizon + 1), got 0");
}

TEST(InstanceValidationTest, OverflowingLiteralIsANonFiniteNumberOfItsField) {
  // JSON cannot hold inf/NaN; 1e999 is the closest a file gets (it overflows to inf).
  const std::string valid = Valid().dump();
  auto replace_first = [&](const std::string& what, const std::string& by) {
    std::string text = valid;
    text.replace(text.find(what), what.size(), by);
    return text;
  };
  EXPECT_EQ(RejectionOfText(replace_first("\"dt\":0.5", "\"dt\":1e999")),
            "dt: expected a finite number, got 1e999 (out of range)");
  EXPECT_THAT(RejectionOfText(replace_first("\"v_max\":20.0", "\"v_max\":-1e999")),
              StartsWith("limits.v_max: expected a finite number"));
  // The third number of the first vehicle's s (-5 + 0.5 (11 + 11) / 2 · 2 = 6).
  EXPECT_THAT(RejectionOfText(replace_first("\"s\":[-5.0,0.5,6.0", "\"s\":[-5.0,0.5,1e999")),
              StartsWith("vehicles[0].s[2]: expected a finite number"));
}

TEST(InstanceValidationTest, NonFiniteNumberInABuiltInstance) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    void (*spoil)(Instance&, double);
    const char* field;
  };
  const Case cases[] = {
      {[](Instance& in, double x) { in.dt = x; }, "dt"},
      {[](Instance& in, double x) { in.limits.v_max = x; }, "limits.v_max"},
      {[](Instance& in, double x) { in.limits.a_max = x; }, "limits.a_max"},
      {[](Instance& in, double x) { in.limits.a_min = -x; }, "limits.a_min"},
      {[](Instance& in, double x) { in.weights.speed = x; }, "weights.speed"},
      {[](Instance& in, double x) { in.weights.lane = x; }, "weights.lane"},
      {[](Instance& in, double x) { in.weights.smooth = x; }, "weights.smooth"},
      {[](Instance& in, double x) { in.margins.nominal = x; }, "margins.nominal"},
      {[](Instance& in, double x) { in.margins.velocity = x; }, "margins.velocity"},
      {[](Instance& in, double x) { in.margins.accel = x; }, "margins.accel"},
      {[](Instance& in, double x) { in.margins.lane = x; }, "margins.lane"},
      {[](Instance& in, double x) { in.ego.s = x; }, "ego.s"},
      {[](Instance& in, double x) { in.ego.v = x; }, "ego.v"},
      {[](Instance& in, double x) { in.ego.length = x; }, "ego.length"},
      {[](Instance& in, double x) { in.vehicles[1].length = x; }, "vehicles[1].length"},
      {[](Instance& in, double x) { in.vehicles[1].s[7] = x; }, "vehicles[1].s[7]"},
      {[](Instance& in, double x) { in.vehicles[2].v[20] = x; }, "vehicles[2].v[20]"},
  };
  for (const Case& c : cases) {
    for (double bad : {nan, inf}) {
      Instance in = test_support::SqueezedMidOvertake();
      c.spoil(in, bad);
      const std::string why = Rejection(in);
      EXPECT_THAT(why, StartsWith(std::string(c.field) + ": expected ")) << c.field;
      EXPECT_THAT(why, HasSubstr(std::isnan(bad) ? "nan" : "inf")) << c.field;
    }
  }
}

TEST(InstanceValidationTest, OutOfRangeValues) {
  struct Case {
    const char* pointer;
    json value;
    const char* message;
  };
  const Case cases[] = {
      {"/horizon", 0, "horizon: expected an integer from 1 to 10000, got 0"},
      {"/horizon", -3, "horizon: expected an integer from 1 to 10000, got -3"},
      {"/horizon", 10001, "horizon: expected an integer from 1 to 10000, got 10001"},
      {"/horizon", 40000000000LL, "horizon: expected an integer of moderate size, got 40000000000"},
      {"/dt", 0.0, "dt: expected a number > 0, got 0"},
      {"/dt", -0.5, "dt: expected a number > 0, got -0.5"},
      {"/limits/v_max", 0.0, "limits.v_max: expected a number > 0, got 0"},
      {"/limits/a_max", -1.0, "limits.a_max: expected a number > 0, got -1"},
      {"/limits/a_min", 0.0, "limits.a_min: expected a number < 0, got 0"},
      {"/limits/a_min", -0.0, "limits.a_min: expected a number < 0, got -0"},
      {"/limits/a_min", 2.0, "limits.a_min: expected a number < 0, got 2"},
      {"/weights/speed", -1.0, "weights.speed: expected a number >= 0, got -1"},
      {"/weights/lane", -0.5, "weights.lane: expected a number >= 0, got -0.5"},
      {"/weights/smooth", -1e-9, "weights.smooth: expected a number >= 0, got -1e-09"},
      {"/margins/nominal", -10.0, "margins.nominal: expected a number >= 0, got -10"},
      {"/margins/velocity", -5.0, "margins.velocity: expected a number >= 0, got -5"},
      {"/margins/accel", -5.0, "margins.accel: expected a number >= 0, got -5"},
      {"/margins/lane", -0.1, "margins.lane: expected a number >= 0, got -0.1"},
      {"/ego/v", -1.0, "ego.v: expected a number >= 0, got -1"},
      {"/ego/lane", 2, "ego.lane: expected 0 (own lane) or 1 (oncoming lane), got 2"},
      {"/ego/lane", -1, "ego.lane: expected 0 (own lane) or 1 (oncoming lane), got -1"},
      {"/ego/length", 0.0, "ego.length: expected a number > 0, got 0"},
      {"/vehicles/1/lane", 3, "vehicles[1].lane: expected 0 (own lane) or 1 (oncoming lane), got 3"},
      {"/vehicles/1/length", -5.0, "vehicles[1].length: expected a number > 0, got -5"},
      {"/vehicles/2/v/4", -0.1, "vehicles[2].v[4]: expected a number >= 0, got -0.1"},
  };
  for (const Case& c : cases) EXPECT_EQ(Rejection(With(c.pointer, c.value)), c.message) << c.pointer;
  // Zero is in range wherever the range is ">= 0"; ego.v may exceed v̄.
  EXPECT_EQ(Rejection(With("/weights/smooth", 0.0)), "accepted");
  EXPECT_EQ(Rejection(With("/margins/lane", 0.0)), "accepted");
  EXPECT_EQ(Rejection(With("/ego/v", 0.0)), "accepted");
  EXPECT_EQ(Rejection(With("/ego/v", 35.0)), "accepted");
  EXPECT_EQ(Rejection(With("/vehicles/2/v/4", 0.0)), "accepted");
}

TEST(InstanceValidationTest, MalformedJsonText) {
  for (const std::string text : {"", "   ", "{", "{\"format\": ", "garbage", "[1, 2", "{\"a\" 1}", "{} trailing"})
    EXPECT_THAT(RejectionOfText(text), StartsWith("malformed JSON: ")) << "text: " << text;
  std::string truncated = Valid().dump();
  truncated.resize(truncated.size() / 2);
  EXPECT_THAT(RejectionOfText(truncated), StartsWith("malformed JSON: "));
}

TEST(InstanceValidationTest, WrongFormatString) {
  EXPECT_EQ(Rejection(With("/format", "overtake-miqp/2")),
            "format: expected \"overtake-miqp/1\", got \"overtake-miqp/2\"");
  EXPECT_EQ(Rejection(With("/format", "")), "format: expected \"overtake-miqp/1\", got \"\"");
}

TEST(InstanceValidationTest, HugeArraysAreRejectedByTheirSize) {
  EXPECT_EQ(Rejection(With("/vehicles/1/s", std::vector<double>(kMaxHorizon + 2, 0.0))),
            "vehicles[1].s: expected at most 10001 numbers, got an array of 10002");
  EXPECT_EQ(Rejection(With("/vehicles", std::vector<json>(kMaxVehicles + 1, json::object()))),
            "vehicles: expected at most 10000 vehicles, got an array of 10001");
}

TEST(InstanceValidationTest, NonObjectTopLevel) {
  EXPECT_EQ(RejectionOfText("[]"), "instance: expected an object, got an array of 0");
  EXPECT_EQ(RejectionOfText("3"), "instance: expected an object, got an integer");
  EXPECT_EQ(RejectionOfText("\"overtake-miqp/1\""), "instance: expected an object, got a string");
  EXPECT_EQ(RejectionOfText("null"), "instance: expected an object, got null");
}

TEST(InstanceValidationTest, FileErrorsNameTheFile) {
  try {
    ReadInstanceFile("/nonexistent/dir/x.json");
    ADD_FAILURE() << "accepted";
  } catch (const InstanceError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/dir/x.json: no such file");
  }
}

}  // namespace
}  // namespace overtake::formulation
