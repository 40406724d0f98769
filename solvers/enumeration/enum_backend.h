// Backend `enum`: every lane sequence with at most `max_switches` switches, each solved
// exactly over u and the disjunction sides (side_search.h). Exact only when every sequence
// of {0,1}^H is covered (max_switches >= H); otherwise its plans are `feasible`, exact false.
#pragma once

#include <string>
#include <vector>

#include "solvers/configured_backend.h"
#include "solvers/node_qp/node_qp.h"
#include "solvers/search_limits.h"
#include "solvers/settings.h"

namespace overtake::solvers::enumeration {

struct EnumSettings {
  int max_switches = 2;  // lane switches allowed per horizon (>= H: all 2^H sequences, exact)
  SearchLimits limits;   // time limit, gap tolerances, node limit (summed over the sequences)
  QpPath qp = QpPath::kAuto;  // node QP path (node_qp.h): dense, sparse, or by the horizon

  std::vector<SettingField> Fields();
  bool IsValid(std::string* why) const;
  double TimeLimitMs() const { return limits.time_limit_ms; }
};

class EnumBackend final : public ConfiguredBackend<EnumSettings> {
 public:
  using ConfiguredBackend::ConfiguredBackend;

  std::string_view name() const override { return "enum"; }
  bool IsExact(const formulation::Instance& instance) const override {
    return settings_.max_switches >= instance.horizon;
  }

 private:
  Solution SolveValidated(const formulation::Instance& instance, const SolveOptions& options,
                          const Deadline& deadline) override;
};

}  // namespace overtake::solvers::enumeration
