// Creates the backend a run configuration names: `solver.backend` and the
// `[solver.<backend>]` table of settings.
#pragma once

#include <memory>
#include <string>

#include "config/config.h"
#include "solvers/backend.h"

namespace overtake::solvers {

// `backend_override` (when not empty) wins over `solver.backend`; with neither, the
// default (fastest exact) backend is used. Settings of other backends' tables are
// accepted but unused. Throws SettingsError / config::ConfigError naming the key.
std::unique_ptr<Backend> BackendFromConfig(config::Config& config, const std::string& backend_override = "");

}  // namespace overtake::solvers
