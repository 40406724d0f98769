// The only place that knows every backend: creation by (case-insensitive) name.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "solvers/backend.h"
#include "solvers/settings.h"

namespace overtake::solvers {

struct SettingDescription {
  std::string name, type, default_value, help;
  std::vector<config::ErasedChoiceField::Option> options;  // a choice's options (name, help), else empty
};

struct BackendInfo {
  std::string name;
  std::string exactness;    // "exact", "heuristic", or the condition under which it is exact
  std::string description;  // one line
  std::vector<SettingDescription> settings;
};

// Every registered backend, in a fixed order.
std::vector<BackendInfo> ListBackends();

// Creates the backend `name` with `values` applied to its default settings.
// Throws SettingsError naming `solver.<name>.<field>` for an unknown or bad setting,
// or `solver.backend` for an unknown backend.
std::unique_ptr<Backend> Create(std::string_view name, const SettingValues& values = {});

// The registered spelling of `name` (matched case-insensitively); throws SettingsError
// naming `solver.backend` when no backend has that name.
std::string CanonicalBackendName(std::string_view name);

// The fastest exact backend.
std::string DefaultBackendName();

}  // namespace overtake::solvers
