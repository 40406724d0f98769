// The common skeleton of a backend configured by a plain settings struct S (with
// Fields(), IsValid(why) and TimeLimitMs()): holds the settings and reports the backend's
// own time limit. Backends derive from it and implement name(), IsExact() and
// SolveValidated().
#pragma once

#include "solvers/backend.h"

namespace overtake::solvers {

template <class S>
class ConfiguredBackend : public Backend {
 public:
  using Settings = S;
  explicit ConfiguredBackend(const Settings& settings) : settings_(settings) {}

  const Settings& settings() const { return settings_; }

 protected:
  double TimeLimitMs() const override { return settings_.TimeLimitMs(); }

  Settings settings_;
};

}  // namespace overtake::solvers
