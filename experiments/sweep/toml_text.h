// Values of a sweep as TOML text (what `overtake simulate --set key=<text>` takes) and their
// JSON form (sweep.json). Strings are quoted and read by toml++; numbers are io::NumberText,
// so that a value has one text everywhere (2.0 is 2, as in the point id flow=2).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace overtake::experiments {

// A TOML basic string written by toml++: "text", with \" \\ \n and control characters escaped.
std::string QuotedString(const std::string& text);
// 2 -> 2, 0.5 -> 0.5, true -> true, "single" -> "single" (a JSON string); text that is no
// TOML scalar (an array) stays a JSON string of itself.
nlohmann::json TomlTextToJson(const std::string& toml_text);
std::string JsonToTomlText(const nlohmann::json& value);
// A value for tables and figure labels: strings unquoted, others as written.
std::string DisplayText(const std::string& toml_text);

}  // namespace overtake::experiments
