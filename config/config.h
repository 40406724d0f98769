// Run configuration: TOML files plus `--set a.b=c` overrides, flattened to dotted keys.
// Every reader takes the keys it knows, so a key that nobody took is reported as
// unknown, by name; the values actually used (defaults included) form the resolved config.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace overtake::config {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `text` as a TOML string: "dense", with quotes, backslashes and control characters escaped.
std::string TomlString(const std::string& text);

class Config {
 public:
  Config() = default;
  static Config FromFile(const std::filesystem::path& path);                    // errors name the file
  static Config FromString(std::string_view toml_text, const std::string& source);

  // Applies "a.b.c=value". The value is read as a TOML value (number, boolean, quoted
  // string, array) when it parses as one, else as a bare string.
  void Set(std::string_view assignment);

  bool Has(const std::string& key) const { return values_.count(key) > 0; }

  // Typed reads with defaults; each marks the key as known and records the value used.
  double Number(const std::string& key, double fallback);
  int Integer(const std::string& key, int fallback);
  bool Boolean(const std::string& key, bool fallback);
  std::string String(const std::string& key, const std::string& fallback);
  std::vector<double> NumberList(const std::string& key, const std::vector<double>& fallback);
  std::vector<std::string> StringList(const std::string& key, const std::vector<std::string>& fallback);
  // Every key below `prefix.` as (rest of key -> value text, strings unquoted); all marked known.
  std::map<std::string, std::string> Subtree(const std::string& prefix);
  // Records a value that a reader resolved itself (e.g. a backend's default settings).
  void Record(const std::string& key, const std::string& toml_value);

  // The TOML text of a resolved key (read or recorded), if any.
  std::optional<std::string> Resolved(const std::string& key) const;

  // Throws ConfigError naming the first key that no reader took.
  void RequireAllKnown() const;
  // The resolved configuration (every value read, defaults included) as TOML text.
  std::string ResolvedToml() const;

 private:
  struct Value {
    std::string toml;    // the value as TOML text: 2.5, true, "bnb", [1, 2]
    std::string source;  // file or "--set"
  };
  const Value* Find(const std::string& key);
  [[noreturn]] void Fail(const std::string& key, const Value& value, const std::string& expected) const;

  std::map<std::string, Value> values_;
  std::set<std::string> known_;
  std::map<std::string, std::string> resolved_;  // key -> TOML value text
};

}  // namespace overtake::config
