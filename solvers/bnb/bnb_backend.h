// Backend `bnb`: the exact branch-and-bound of disjunctive_search.h on the step options of
// step_options.h, node relaxations solved by the project's active-set QP warm-started from
// the parent. Exact: `optimal` means within the gap tolerances of the global minimum.
#pragma once

#include <string>
#include <vector>

#include "solvers/configured_backend.h"
#include "solvers/settings.h"

namespace overtake::solvers::bnb {

struct BnbSettings {
  double time_limit_ms = 500.0;   // wall-time limit of one solve, ms
  double absolute_gap = 1e-6;     // optimal when objective - bound <= absolute_gap, or
  double relative_gap = 1e-6;     //   objective - bound <= relative_gap |objective|
  int node_limit = 10000000;      // stop after this many nodes (then `feasible` or `time_limit`)

  std::vector<SettingField> Fields();
  bool IsValid(std::string* why) const;
};

class BnbBackend final : public ConfiguredBackend<BnbSettings> {
 public:
  using ConfiguredBackend::ConfiguredBackend;

  std::string_view name() const override { return "bnb"; }
  bool IsExact(const formulation::Instance&) const override { return true; }

 private:
  Solution SolveValidated(const formulation::Instance& instance, const SolveOptions& options,
                          const Deadline& deadline) override;
};

}  // namespace overtake::solvers::bnb
