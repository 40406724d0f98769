#include "formulation/instance_io.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace overtake::formulation {
namespace {

using nlohmann::json;

std::string TypeName(const json& value) {
  if (value.is_number_integer()) return "an integer";
  if (value.is_number()) return "a number";
  if (value.is_string()) return "a string";
  if (value.is_boolean()) return "a boolean";
  if (value.is_null()) return "null";
  if (value.is_array()) return "an array of " + std::to_string(value.size());
  return "an object";
}

[[noreturn]] void Fail(const std::string& field, const std::string& expected,
                       const std::string& got) {
  throw InstanceError(field + ": expected " + expected + ", got " + got);
}

// Reads fields of one JSON object; `path` is the object's own field path ("" at the top).
class ObjectReader {
 public:
  ObjectReader(const json& object, std::string path) : object_(object), path_(std::move(path)) {
    if (!object_.is_object()) Fail(path_.empty() ? "instance" : path_, "an object", TypeName(object_));
  }

  std::string Field(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  const json& Get(const std::string& key) const {
    auto it = object_.find(key);
    if (it == object_.end()) Fail(Field(key), "a value", "nothing (missing)");
    return *it;
  }

  double Number(const std::string& key) const { return AsNumber(Get(key), Field(key)); }

  int Integer(const std::string& key) const {
    const json& value = Get(key);
    if (!value.is_number_integer()) Fail(Field(key), "an integer", TypeName(value));
    const auto n = value.get<std::int64_t>();
    if (n < -1'000'000'000 || n > 1'000'000'000) Fail(Field(key), "an integer of moderate size", std::to_string(n));
    return static_cast<int>(n);
  }

  std::string String(const std::string& key) const {
    const json& value = Get(key);
    if (!value.is_string()) Fail(Field(key), "a string", TypeName(value));
    return value.get<std::string>();
  }

  std::vector<double> Numbers(const std::string& key, std::size_t max_size) const {
    const json& value = Get(key);
    if (!value.is_array()) Fail(Field(key), "an array of numbers", TypeName(value));
    if (value.size() > max_size)
      Fail(Field(key), "at most " + std::to_string(max_size) + " numbers", TypeName(value));
    std::vector<double> out;
    out.reserve(value.size());
    for (std::size_t i = 0; i < value.size(); ++i)
      out.push_back(AsNumber(value[i], Field(key) + "[" + std::to_string(i) + "]"));
    return out;
  }

  static double AsNumber(const json& value, const std::string& field) {
    if (!value.is_number()) Fail(field, "a number", TypeName(value));
    const double x = value.get<double>();
    if (!std::isfinite(x)) Fail(field, "a finite number", "a non-finite number");
    return x;
  }

 private:
  const json& object_;
  std::string path_;
};

std::string Show(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

void CheckRange(bool ok, const std::string& field, const std::string& expected, double value) {
  if (!ok) Fail(field, expected, Show(value));
}

void CheckLane(int lane, const std::string& field) {
  if (lane != kOwnLane && lane != kOncomingLane) Fail(field, "0 (own lane) or 1 (oncoming lane)", std::to_string(lane));
}

Vehicle ReadVehicle(const json& value, const std::string& path) {
  const ObjectReader r(value, path);
  Vehicle veh;
  if (value.contains("id")) {
    const json& id = value["id"];
    if (id.is_string()) veh.id = id.get<std::string>();
    else if (id.is_number_integer()) veh.id = std::to_string(id.get<std::int64_t>());
    else Fail(r.Field("id"), "a string", TypeName(id));
  }
  veh.lane = r.Integer("lane");
  veh.length = r.Number("length");
  veh.s = r.Numbers("s", kMaxHorizon + 1);
  veh.v = r.Numbers("v", kMaxHorizon + 1);
  return veh;
}

// SAX handler that follows the field path ("vehicles[0].s[3]") and records it, with the
// offending token, when the parser reports an error.
class FieldOfParseError : public nlohmann::json_sax<json> {
 public:
  std::string field, token;

  bool null() override { return Value(); }
  bool boolean(bool) override { return Value(); }
  bool number_integer(number_integer_t) override { return Value(); }
  bool number_unsigned(number_unsigned_t) override { return Value(); }
  bool number_float(number_float_t, const string_t&) override { return Value(); }
  bool string(string_t&) override { return Value(); }
  bool binary(binary_t&) override { return Value(); }
  bool start_object(std::size_t) override { return Push(false); }
  bool key(string_t& name) override {
    frames_.back().key = name;
    return true;
  }
  bool end_object() override { return Pop(); }
  bool start_array(std::size_t) override { return Push(true); }
  bool end_array() override { return Pop(); }
  bool parse_error(std::size_t, const std::string& last_token, const nlohmann::detail::exception&) override {
    for (const Frame& f : frames_) {
      if (f.array) {
        field.append("[").append(std::to_string(f.index)).append("]");
      } else {
        if (!field.empty()) field.append(".");
        field.append(f.key);
      }
    }
    token = last_token;
    return false;
  }

 private:
  struct Frame {
    bool array = false;
    std::size_t index = 0;  // next element of an array
    std::string key;        // current key of an object
  };
  bool Value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    return true;
  }
  bool Push(bool array) {
    frames_.push_back({array, 0, ""});
    return true;
  }
  bool Pop() {
    frames_.pop_back();
    return Value();
  }
  std::vector<Frame> frames_;
};

}  // namespace

void ValidateInstance(const Instance& in) {
  if (in.horizon < 1 || in.horizon > kMaxHorizon)
    Fail("horizon", "an integer from 1 to " + std::to_string(kMaxHorizon), std::to_string(in.horizon));
  auto finite = [](double x) { return std::isfinite(x); };
  auto positive = [&](double x, const char* field) { CheckRange(finite(x) && x > 0, field, "a number > 0", x); };
  auto nonnegative = [&](double x, const char* field) { CheckRange(finite(x) && x >= 0, field, "a number >= 0", x); };
  positive(in.dt, "dt");
  positive(in.limits.v_max, "limits.v_max");
  positive(in.limits.a_max, "limits.a_max");
  CheckRange(finite(in.limits.a_min) && in.limits.a_min < 0, "limits.a_min", "a number < 0", in.limits.a_min);
  nonnegative(in.weights.speed, "weights.speed");
  nonnegative(in.weights.lane, "weights.lane");
  nonnegative(in.weights.smooth, "weights.smooth");
  nonnegative(in.margins.nominal, "margins.nominal");
  nonnegative(in.margins.velocity, "margins.velocity");
  nonnegative(in.margins.accel, "margins.accel");
  nonnegative(in.margins.lane, "margins.lane");
  CheckRange(finite(in.ego.s), "ego.s", "a finite number", in.ego.s);
  nonnegative(in.ego.v, "ego.v");
  CheckLane(in.ego.lane, "ego.lane");
  positive(in.ego.length, "ego.length");
  if (in.vehicles.size() > static_cast<std::size_t>(kMaxVehicles))
    Fail("vehicles", "at most " + std::to_string(kMaxVehicles) + " vehicles", std::to_string(in.vehicles.size()));
  const std::size_t points = static_cast<std::size_t>(in.horizon) + 1;
  for (std::size_t p = 0; p < in.vehicles.size(); ++p) {
    const Vehicle& veh = in.vehicles[p];
    const std::string path = "vehicles[" + std::to_string(p) + "]";
    CheckLane(veh.lane, path + ".lane");
    CheckRange(finite(veh.length) && veh.length > 0, path + ".length", "a number > 0", veh.length);
    for (const auto& [name, series] : {std::pair{"s", &veh.s}, std::pair{"v", &veh.v}}) {
      const std::string field = path + "." + name;
      if (series->size() != points)
        Fail(field, std::to_string(points) + " numbers (horizon + 1)", std::to_string(series->size()));
      for (std::size_t j = 0; j < points; ++j) {
        const double x = (*series)[j];
        const std::string at = field + "[" + std::to_string(j) + "]";
        if (name == std::string("v")) CheckRange(finite(x) && x >= 0, at, "a number >= 0", x);
        else CheckRange(finite(x), at, "a finite number", x);
      }
    }
  }
}

Instance InstanceFromJson(const json& value) {
  const ObjectReader top(value, "");
  const std::string format = top.String("format");
  if (format != kInstanceFormat) Fail("format", "\"" + std::string(kInstanceFormat) + "\"", "\"" + format + "\"");
  Instance in;
  in.horizon = top.Integer("horizon");
  // Reject an absurd horizon before reading arrays sized by it.
  if (in.horizon < 1 || in.horizon > kMaxHorizon)
    Fail("horizon", "an integer from 1 to " + std::to_string(kMaxHorizon), std::to_string(in.horizon));
  in.dt = top.Number("dt");
  const ObjectReader limits(top.Get("limits"), "limits");
  in.limits = {limits.Number("v_max"), limits.Number("a_max"), limits.Number("a_min")};
  const ObjectReader weights(top.Get("weights"), "weights");
  in.weights = {weights.Number("speed"), weights.Number("lane"), weights.Number("smooth")};
  const ObjectReader margins(top.Get("margins"), "margins");
  in.margins = {margins.Number("nominal"), margins.Number("velocity"), margins.Number("accel"),
                margins.Number("lane")};
  const ObjectReader ego(top.Get("ego"), "ego");
  in.ego = {ego.Number("s"), ego.Number("v"), ego.Integer("lane"), ego.Number("length")};
  const json& vehicles = top.Get("vehicles");
  if (!vehicles.is_array()) Fail("vehicles", "an array of vehicle objects", TypeName(vehicles));
  if (vehicles.size() > static_cast<std::size_t>(kMaxVehicles))
    Fail("vehicles", "at most " + std::to_string(kMaxVehicles) + " vehicles", TypeName(vehicles));
  for (std::size_t p = 0; p < vehicles.size(); ++p)
    in.vehicles.push_back(ReadVehicle(vehicles[p], "vehicles[" + std::to_string(p) + "]"));
  ValidateInstance(in);
  return in;
}

Instance ParseInstance(std::string_view text) {
  json value;
  try {
    value = json::parse(text);
  } catch (const json::out_of_range& e) {
    // A literal like 1e999 overflows to infinity: the parser rejects it (exception 406)
    // before a DOM exists, so find the field it belongs to with a second, path-tracking pass.
    FieldOfParseError where;
    json::sax_parse(text, &where);
    Fail(where.field.empty() ? "instance" : where.field, "a finite number", where.token + " (out of range)");
  } catch (const json::exception& e) {
    throw InstanceError(std::string("malformed JSON: ") + e.what());
  }
  return InstanceFromJson(value);
}

Instance ReadInstanceFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InstanceError(path.string() + ": is a folder; expected an overtake-miqp/1 JSON file");
  }
  if (!std::filesystem::exists(path, ec)) throw InstanceError(path.string() + ": no such file");
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InstanceError(path.string() + ": cannot open file (not readable)");
  std::ostringstream text;
  text << file.rdbuf();
  try {
    return ParseInstance(text.str());
  } catch (const InstanceError& e) {
    throw InstanceError(path.string() + ": " + e.what());
  }
}

json InstanceToJson(const Instance& in) {
  json vehicles = json::array();
  for (const Vehicle& veh : in.vehicles)
    vehicles.push_back({{"id", veh.id}, {"lane", veh.lane}, {"length", veh.length}, {"s", veh.s}, {"v", veh.v}});
  return {
      {"format", kInstanceFormat},
      {"horizon", in.horizon},
      {"dt", in.dt},
      {"limits", {{"v_max", in.limits.v_max}, {"a_max", in.limits.a_max}, {"a_min", in.limits.a_min}}},
      {"weights", {{"speed", in.weights.speed}, {"lane", in.weights.lane}, {"smooth", in.weights.smooth}}},
      {"margins",
       {{"nominal", in.margins.nominal}, {"velocity", in.margins.velocity}, {"accel", in.margins.accel},
        {"lane", in.margins.lane}}},
      {"ego", {{"s", in.ego.s}, {"v", in.ego.v}, {"lane", in.ego.lane}, {"length", in.ego.length}}},
      {"vehicles", vehicles},
  };
}

std::string SerializeInstance(const Instance& instance) { return InstanceToJson(instance).dump(1) + "\n"; }

}  // namespace overtake::formulation
