// How a backend joins the registry: a name, its exactness, and its Settings type.
// A backend class B provides `using Settings = ...;` (with Fields() and IsValid(why)),
// a constructor B(const Settings&), and is listed once in registry.cc.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "solvers/registry.h"

namespace overtake::solvers {

struct RegistryEntry {
  BackendInfo info;
  std::function<std::unique_ptr<Backend>(const SettingValues&)> create;
};

template <class B>
RegistryEntry MakeEntry(std::string name, std::string exactness, std::string description) {
  RegistryEntry entry;
  entry.info.name = name;
  entry.info.exactness = std::move(exactness);
  entry.info.description = std::move(description);
  typename B::Settings defaults;
  for (const SettingField& f : defaults.Fields()) {
    SettingDescription d{f.name, std::string(f.TypeName()), f.ValueText(), f.help, {}};
    if (const config::ErasedChoiceField* choice = f.Choice()) d.options = choice->options;
    entry.info.settings.push_back(std::move(d));
  }
  entry.create = [name](const SettingValues& values) -> std::unique_ptr<Backend> {
    typename B::Settings settings;
    const std::string prefix = "solver." + name + ".";
    ApplySettings(settings.Fields(), values, prefix);
    std::string why;
    if (!settings.IsValid(&why)) throw SettingsError(prefix + why);
    return std::make_unique<B>(settings);
  };
  return entry;
}

}  // namespace overtake::solvers
