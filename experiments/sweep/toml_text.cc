#include "experiments/sweep/toml_text.h"

#include <optional>
#include <sstream>

#include <toml++/toml.h>

#include "io/number_text.h"

namespace overtake::experiments {
namespace {

// The value of "v = <text>", or nullopt when the text is no TOML value.
std::optional<toml::table> ParseValue(const std::string& toml_text) {
  try {
    return toml::parse("v = " + toml_text);
  } catch (const toml::parse_error&) {
    return std::nullopt;
  }
}

}  // namespace

std::string QuotedString(const std::string& text) {
  // Without allow_literal_strings toml++ writes a basic string ("..."), the form point ids and
  // sweep files use; tabs and UTF-8 stay as they are.
  constexpr auto kFlags = toml::format_flags::allow_unicode_strings | toml::format_flags::allow_real_tabs_in_strings;
  std::ostringstream out;
  out << toml::toml_formatter(toml::value<std::string>(text), kFlags);
  return out.str();
}

std::string DisplayText(const std::string& toml_text) {
  const auto parsed = ParseValue(toml_text);
  const auto* text = parsed ? parsed->get("v")->as_string() : nullptr;
  return text != nullptr ? text->get() : toml_text;
}

nlohmann::json TomlTextToJson(const std::string& toml_text) {
  const auto parsed = ParseValue(toml_text);
  const toml::node* v = parsed ? parsed->get("v") : nullptr;
  if (v == nullptr) return toml_text;
  if (const auto* s = v->as_string()) return s->get();
  if (const auto* b = v->as_boolean()) return b->get();
  if (const auto* i = v->as_integer()) return i->get();
  if (const auto* x = v->as_floating_point()) return x->get();
  return toml_text;
}

std::string JsonToTomlText(const nlohmann::json& value) {
  if (value.is_string()) return QuotedString(value.get<std::string>());
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_number_integer()) return std::to_string(value.get<long long>());
  if (value.is_number()) return io::NumberText(value.get<double>());
  return value.dump();
}

}  // namespace overtake::experiments
