// Backend settings addressed by name: each backend's Settings struct lists its fields
// (name, help, pointer into the struct), so that configs, `--set` and `overtake backends`
// reach every field through one mechanism. A field is a number, an integer, a boolean or a
// choice (an enum class with named options, config/choice.h).
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "config/choice.h"

namespace overtake::solvers {

// A rejected setting; what() names the key and the expected form.
class SettingsError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct SettingField {
  std::string name;  // e.g. "time_limit_ms"
  std::string help;  // meaning and unit, one line
  // The field inside a settings struct; a choice is given as config::ErasedChoice(&field).
  std::variant<double*, int*, bool*, config::ErasedChoiceField> target;

  std::string ValueText() const;      // current value, as a config would write it
  std::string_view TypeName() const;  // "number", "integer", "boolean" or "choice"
  // Parses `text` into the field; throws SettingsError naming `key` (for a choice, also
  // listing the options).
  void Assign(std::string_view text, const std::string& key) const;
  // The options of a choice field, nullptr for the other types.
  const config::ErasedChoiceField* Choice() const { return std::get_if<config::ErasedChoiceField>(&target); }
};

// Field name -> value text, e.g. {"max_switches", "4"}.
using SettingValues = std::map<std::string, std::string>;

// Assigns every value to the field of that name; an unknown name is a SettingsError
// naming `prefix + name` and listing the known ones.
void ApplySettings(const std::vector<SettingField>& fields, const SettingValues& values,
                   const std::string& prefix);

// For IsValid(why): sets *why to "field: expected <expected>, got <got>" and returns false.
bool RejectSetting(std::string* why, std::string_view field, std::string_view expected, double got);

// Settings every backend has.
struct CommonSettings {
  double time_limit_ms = 500.0;   // wall-time limit of one solve, ms (the paper's control period)
};

}  // namespace overtake::solvers
