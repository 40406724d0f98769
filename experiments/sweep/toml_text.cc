#include "experiments/sweep/toml_text.h"

#include <cstdio>
#include <cstdlib>

namespace overtake::experiments {

std::string NumberText(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.15g", x);
  if (std::strtod(buf, nullptr) != x) std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string QuotedString(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string DisplayText(const std::string& toml_text) {
  if (toml_text.size() < 2 || toml_text.front() != '"') return toml_text;
  std::string out;
  for (std::size_t i = 1; i + 1 < toml_text.size(); ++i) {
    if (toml_text[i] == '\\' && i + 2 < toml_text.size()) {
      ++i;
      out += toml_text[i] == 'n' ? '\n' : toml_text[i];
      continue;
    }
    out += toml_text[i];
  }
  return out;
}

nlohmann::json TomlTextToJson(const std::string& toml_text) {
  if (!toml_text.empty() && toml_text.front() == '"') return DisplayText(toml_text);
  if (toml_text == "true" || toml_text == "false") return toml_text == "true";
  char* end = nullptr;
  const long long i = std::strtoll(toml_text.c_str(), &end, 10);
  if (end != nullptr && *end == '\0' && !toml_text.empty()) return i;
  const double x = std::strtod(toml_text.c_str(), &end);
  if (end != nullptr && *end == '\0' && !toml_text.empty()) return x;
  return toml_text;
}

std::string JsonToTomlText(const nlohmann::json& value) {
  if (value.is_string()) return QuotedString(value.get<std::string>());
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_number_integer()) return std::to_string(value.get<long long>());
  if (value.is_number()) return NumberText(value.get<double>());
  return value.dump();
}

}  // namespace overtake::experiments
