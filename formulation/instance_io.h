// Reading and writing instances in the overtake-miqp/1 JSON format, with validation
// that names the offending field and the expected form.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "formulation/instance.h"

namespace overtake::formulation {

inline constexpr std::string_view kInstanceFormat = "overtake-miqp/1";
inline constexpr int kMaxHorizon = 10000;   // larger horizons are rejected as malformed
inline constexpr int kMaxVehicles = 10000;  // likewise for the vehicle list

// A rejected instance. what() reads "<field>: <what was expected>, got <what was found>",
// prefixed with the file name when read from a file.
class InstanceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

Instance InstanceFromJson(const nlohmann::json& json);
Instance ParseInstance(std::string_view text);                 // JSON text
Instance ReadInstanceFile(const std::filesystem::path& path);  // errors name the file

nlohmann::json InstanceToJson(const Instance& instance);
std::string SerializeInstance(const Instance& instance);  // pretty JSON, lossless doubles

// Checks the ranges of docs/formulation.md on an instance built in code; throws
// InstanceError naming the field. InstanceFromJson applies the same checks.
void ValidateInstance(const Instance& instance);

}  // namespace overtake::formulation
