// Scalar values as TOML text (what `--set key=<text>` takes) and their JSON form (sweep.json).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace overtake::experiments {

// A number that reads back as the same double: the shorter of %.15g and %.17g.
std::string NumberText(double x);
// "text" with \" \\ and \n escaped.
std::string QuotedString(const std::string& text);
// 2 -> 2, 0.5 -> 0.5, true -> true, "single" -> "single" (a JSON string).
nlohmann::json TomlTextToJson(const std::string& toml_text);
std::string JsonToTomlText(const nlohmann::json& value);
// A value for tables and figure labels: strings unquoted, others as written.
std::string DisplayText(const std::string& toml_text);

}  // namespace overtake::experiments
