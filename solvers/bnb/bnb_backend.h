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
  // Joint (s, u) propagation (joint_reach.h) at every node once this many nodes have been
  // explored (0: from the root's children on; -1: never, the root's presolve only). It halves
  // the nodes of large trees but doubles the cost of a node (docs/decisions/core.md).
  int joint_reach_after_nodes = 1000;

  std::vector<SettingField> Fields() {
    std::vector<SettingField> fields = limits.Fields();
    fields.push_back(QpPathField(&qp));
    fields.push_back({"joint_reach_after_nodes",
                      "propagate positions and speeds jointly at every node once this many nodes are explored "
                      "(0: at every node, -1: at the root only)",
                      &joint_reach_after_nodes});
    return fields;
  }
  bool IsValid(std::string* why) const {
    if (joint_reach_after_nodes < -1)
      return RejectSetting(why, "joint_reach_after_nodes", "an integer >= -1", joint_reach_after_nodes);
    return limits.IsValid(why);
  }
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
