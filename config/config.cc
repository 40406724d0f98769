#include "config/config.h"

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <toml++/toml.h>

#include "io/number_text.h"

namespace overtake::config {
namespace {

// A TOML float: io::NumberText, with ".0" when that reads as an integer (toml++ writes floats
// with 17 digits: 0.1 as 0.10000000000000001).
std::string FloatText(double x) {
  std::string text = io::NumberText(x);
  if (text.find_first_of(".en") == std::string::npos) text += ".0";  // "inf" and "nan" have an n
  return text;
}

// A value as TOML text, written by toml++ except for a float (FloatText); floats inside
// arrays are toml++'s.
std::string NodeToToml(const toml::node& node) {
  if (const auto* x = node.as_floating_point()) return FloatText(x->get());
  std::ostringstream out;
  if (const auto* table = node.as_table()) out << toml::toml_formatter(*table);
  else if (const auto* array = node.as_array()) out << toml::toml_formatter(*array);
  else node.visit([&](const auto& v) { out << toml::toml_formatter(v); });
  return out.str();
}

void Flatten(const toml::table& table, const std::string& prefix, const std::string& source,
             std::map<std::string, std::string>* out) {
  for (const auto& [key, node] : table) {
    const std::string name = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (const auto* sub = node.as_table()) Flatten(*sub, name, source, out);
    else (*out)[name] = NodeToToml(node);
  }
}

// Parses "v = <text>" and returns the node, or nullopt when it is no TOML value.
std::optional<toml::table> ParseValue(std::string_view text) {
  try {
    return toml::parse("v = " + std::string(text));
  } catch (const toml::parse_error&) {
    return std::nullopt;
  }
}

}  // namespace

std::string TomlString(const std::string& text) {
  std::ostringstream out;
  out << toml::toml_formatter(toml::value<std::string>(text));
  return out.str();
}

Config Config::FromString(std::string_view toml_text, const std::string& source) {
  toml::table table;
  try {
    table = toml::parse(toml_text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream out;
    out << source << ":" << e.source().begin.line << ":" << e.source().begin.column << ": "
        << e.description();
    throw ConfigError(out.str());
  }
  std::map<std::string, std::string> flat;
  Flatten(table, "", source, &flat);
  Config config;
  for (auto& [key, text] : flat) config.values_[key] = {text, source};
  return config;
}

Config Config::FromFile(const std::filesystem::path& path) {
  std::error_code ec;
  // An ifstream opens a folder and reads it as empty: that would be a config of defaults.
  if (std::filesystem::is_directory(path, ec)) throw ConfigError(path.string() + ": is a folder; expected a TOML config file");
  std::ifstream file(path);
  if (!file) throw ConfigError(path.string() + ": cannot open config file");
  std::ostringstream text;
  text << file.rdbuf();
  return FromString(text.str(), path.string());
}

void Config::Set(std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw ConfigError("--set " + std::string(assignment) + ": expected key=value, e.g. sim.seed=7");
  const std::string key(assignment.substr(0, eq));
  const std::string_view text = assignment.substr(eq + 1);
  const auto parsed = ParseValue(text);
  if (parsed && !parsed->get("v")->is_table()) values_[key] = {NodeToToml(*parsed->get("v")), "--set"};
  else values_[key] = {TomlString(std::string(text)), "--set"};
}

const Config::Value* Config::Find(const std::string& key) {
  known_.insert(key);
  auto it = values_.find(key);
  return it == values_.end() ? nullptr : &it->second;
}

void Config::Fail(const std::string& key, const Value& value, const std::string& expected) const {
  throw ConfigError(value.source + ": " + key + ": expected " + expected + ", got " + value.toml);
}

double Config::Number(const std::string& key, double fallback) {
  double result = fallback;
  if (const Value* v = Find(key)) {
    const auto node = ParseValue(v->toml);
    const auto x = node ? node->get("v")->value<double>() : std::nullopt;
    if (!x || !(node->get("v")->is_number())) Fail(key, *v, "a number");
    result = *x;
  }
  resolved_[key] = FloatText(result);
  return result;
}

int Config::Integer(const std::string& key, int fallback) {
  int result = fallback;
  if (const Value* v = Find(key)) {
    const auto node = ParseValue(v->toml);
    if (!node || !node->get("v")->is_integer()) Fail(key, *v, "an integer");
    const std::int64_t wide = *node->get("v")->value<std::int64_t>();
    if (wide < std::numeric_limits<int>::min() || wide > std::numeric_limits<int>::max())
      Fail(key, *v, "an integer from " + std::to_string(std::numeric_limits<int>::min()) + " to " +
                        std::to_string(std::numeric_limits<int>::max()));
    result = static_cast<int>(wide);
  }
  resolved_[key] = std::to_string(result);
  return result;
}

bool Config::Boolean(const std::string& key, bool fallback) {
  bool result = fallback;
  if (const Value* v = Find(key)) {
    const auto node = ParseValue(v->toml);
    if (!node || !node->get("v")->is_boolean()) Fail(key, *v, "true or false");
    result = *node->get("v")->value<bool>();
  }
  resolved_[key] = result ? "true" : "false";
  return result;
}

std::string Config::String(const std::string& key, const std::string& fallback) {
  std::string result = fallback;
  if (const Value* v = Find(key)) {
    const auto node = ParseValue(v->toml);
    if (!node || !node->get("v")->is_string()) Fail(key, *v, "a string");
    result = *node->get("v")->value<std::string>();
  }
  resolved_[key] = TomlString(result);
  return result;
}

std::vector<double> Config::NumberList(const std::string& key, const std::vector<double>& fallback) {
  std::vector<double> result = fallback;
  if (const Value* v = Find(key)) {
    const auto node = ParseValue(v->toml);
    const toml::array* array = node ? node->get("v")->as_array() : nullptr;
    if (array == nullptr) Fail(key, *v, "an array of numbers");
    result.clear();
    for (const auto& item : *array) {
      if (!item.is_number()) Fail(key, *v, "an array of numbers");
      result.push_back(*item.value<double>());
    }
  }
  toml::array out;
  for (double x : result) out.push_back(x);
  resolved_[key] = NodeToToml(out);
  return result;
}

std::vector<std::string> Config::StringList(const std::string& key, const std::vector<std::string>& fallback) {
  std::vector<std::string> result = fallback;
  if (const Value* v = Find(key)) {
    const auto node = ParseValue(v->toml);
    const toml::array* array = node ? node->get("v")->as_array() : nullptr;
    if (array == nullptr) Fail(key, *v, "an array of strings");
    result.clear();
    for (const auto& item : *array) {
      if (!item.is_string()) Fail(key, *v, "an array of strings");
      result.push_back(*item.value<std::string>());
    }
  }
  toml::array out;
  for (const auto& x : result) out.push_back(x);
  resolved_[key] = NodeToToml(out);
  return result;
}

std::map<std::string, std::string> Config::Subtree(const std::string& prefix) {
  std::map<std::string, std::string> out;
  const std::string head = prefix + ".";
  for (const auto& [key, value] : values_) {
    if (key.rfind(head, 0) != 0) continue;
    known_.insert(key);
    const auto node = ParseValue(value.toml);
    const auto text = node ? node->get("v")->value<std::string>() : std::nullopt;
    out[key.substr(head.size())] = text && node->get("v")->is_string() ? *text : value.toml;
  }
  return out;
}

void Config::Record(const std::string& key, const std::string& toml_value) { resolved_[key] = toml_value; }

void Config::RequireAllKnown() const {
  for (const auto& [key, value] : values_)
    if (!known_.count(key)) throw ConfigError(value.source + ": " + key + ": unknown key");
}

std::optional<std::string> Config::Resolved(const std::string& key) const {
  const auto it = resolved_.find(key);
  if (it == resolved_.end()) return std::nullopt;
  return it->second;
}

std::string Config::ResolvedToml() const {
  // Group dotted keys under their table: "a.b.c" -> [a.b] c = ...
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> tables;
  for (const auto& [key, value] : resolved_) {
    const auto dot = key.rfind('.');
    if (dot == std::string::npos) tables[""].push_back({key, value});
    else tables[key.substr(0, dot)].push_back({key.substr(dot + 1), value});
  }
  std::ostringstream out;
  for (const auto& [table, entries] : tables) {
    if (!table.empty()) out << "\n[" << table << "]\n";
    for (const auto& [name, value] : entries) out << name << " = " << value << "\n";
  }
  return out.str();
}

}  // namespace overtake::config
