// Backend `bnb`: the exact branch-and-bound of disjunctive_search.h on the step options of
// step_options.h, node relaxations solved by the project's active-set QP warm-started from
// the parent. Exact: `optimal` means within the gap tolerances of the global minimum.
#pragma once

#include <string>
#include <vector>

#include "solvers/configured_backend.h"
#include "solvers/node_qp/node_qp.h"
#include "solvers/search_limits.h"
#include "solvers/settings.h"

namespace overtake::solvers::bnb {

struct BnbSettings {
  SearchLimits limits;        // time limit, gap tolerances, node limit
  QpPath qp = QpPath::kAuto;  // node QP path (node_qp.h): dense, sparse, or by the horizon

  std::vector<SettingField> Fields() {
    std::vector<SettingField> fields = limits.Fields();
    fields.push_back(QpPathField(&qp));
    return fields;
  }
  bool IsValid(std::string* why) const { return limits.IsValid(why); }
  double TimeLimitMs() const { return limits.time_limit_ms; }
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
