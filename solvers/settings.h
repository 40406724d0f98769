// Backend settings addressed by name: each backend's Settings struct lists its fields
// (name, help, pointer into the struct), so that configs, `--set` and `overtake backends`
// reach every field through one mechanism.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace overtake::solvers {

// A rejected setting; what() names the key and the expected form.
class SettingsError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct SettingField {
  std::string name;                              // e.g. "time_limit_ms"
  std::string help;                              // meaning and unit, one line
  std::variant<double*, int*, bool*> target;     // the field inside a settings struct

  std::string ValueText() const;                 // current value, as a config would write it
  std::string_view TypeName() const;             // "number", "integer" or "boolean"
  // Parses `text` into the field; throws SettingsError naming `key`.
  void Assign(std::string_view text, const std::string& key) const;
};

// Field name -> value text, e.g. {"max_switches", "4"}.
using SettingValues = std::map<std::string, std::string>;

// Assigns every value to the field of that name; an unknown name is a SettingsError
// naming `prefix + name` and listing the known ones.
void ApplySettings(const std::vector<SettingField>& fields, const SettingValues& values,
                   const std::string& prefix);

// Settings every backend has.
struct CommonSettings {
  double time_limit_ms = 500.0;   // wall-time limit of one solve, ms (the paper's control period)
};

}  // namespace overtake::solvers
