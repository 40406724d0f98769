// The choice kind: a setting whose value is one of a few named options, held as an enum
// class. Each enum declares its options once, by specializing ChoiceNames:
//
//   template <> struct config::ChoiceNames<control::Mode> {
//     static constexpr std::array<config::ChoiceOption<control::Mode>, 3> options{{
//         {control::Mode::kSingle, "single", "own sensors only"}, ...}};
//   };
//
// and then converts to and from text here only: ToString, ParseChoice (a wrong name is a
// ConfigError naming the key and listing the options) and ErasedChoice (for settings tables
// that hold fields of many types, such as a backend's settings).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "config/config.h"

namespace overtake::config {

template <class E>
struct ChoiceOption {
  E value;
  std::string_view name;  // the config text, e.g. "cooperative"
  std::string_view help;  // one line: what the option does
};

// Specialize with `static constexpr std::array<ChoiceOption<E>, N> options`.
template <class E>
struct ChoiceNames;

template <class E>
std::string_view ToString(E value) {
  for (const ChoiceOption<E>& o : ChoiceNames<E>::options)
    if (o.value == value) return o.name;
  return "?";
}

// "single | cooperative | global"
template <class E>
std::string OptionList() {
  std::string list;
  for (const ChoiceOption<E>& o : ChoiceNames<E>::options) list += (list.empty() ? "" : " | ") + std::string(o.name);
  return list;
}

// The option named `text`; throws ConfigError "`key`: expected one of a | b | c, got "text"".
template <class E>
E ParseChoice(std::string_view text, std::string_view key) {
  for (const ChoiceOption<E>& o : ChoiceNames<E>::options)
    if (o.name == text) return o.value;
  throw ConfigError(std::string(key) + ": expected one of " + OptionList<E>() + ", got \"" + std::string(text) + "\"");
}

// A choice field seen through its names only: what a table of settings of mixed types
// stores, lists (`overtake backends`) and assigns.
struct ErasedChoiceField {
  struct Option {
    std::string name, help;
  };
  std::vector<Option> options;
  std::string (*get)(const void* target) = nullptr;
  void (*set)(void* target, std::string_view text, std::string_view key) = nullptr;
  void* target = nullptr;

  std::string ValueText() const { return get(target); }
  // Throws ConfigError naming `key` and the options when `text` is none of them.
  void Assign(std::string_view text, std::string_view key) const { set(target, text, key); }
};

template <class E>
ErasedChoiceField ErasedChoice(E* target) {
  ErasedChoiceField field;
  for (const ChoiceOption<E>& o : ChoiceNames<E>::options) field.options.push_back({std::string(o.name), std::string(o.help)});
  field.get = [](const void* t) { return std::string(ToString(*static_cast<const E*>(t))); };
  field.set = [](void* t, std::string_view text, std::string_view key) { *static_cast<E*>(t) = ParseChoice<E>(text, key); };
  field.target = target;
  return field;
}

// Reads a choice key of a Config (default `fallback`), records its name in the resolved config.
template <class E>
E ReadChoice(Config& config, const std::string& key, E fallback) {
  return ParseChoice<E>(config.String(key, std::string(ToString(fallback))), key);
}

}  // namespace overtake::config
