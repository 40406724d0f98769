#include "solvers/qp/qp_settings.h"

namespace overtake::qp {

bool QpSettings::IsValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why != nullptr) *why = text;
    return false;
  };
  if (!(primal_tolerance > 0.0)) return fail("primal_tolerance must be > 0");
  if (!(dual_tolerance > 0.0)) return fail("dual_tolerance must be > 0");
  if (!(dependence_tolerance > 0.0 && dependence_tolerance < 1.0)) return fail("dependence_tolerance must be in (0, 1)");
  if (max_iterations < 1) return fail("max_iterations must be >= 1");
  if (!(pd_tolerance > 0.0)) return fail("pd_tolerance must be > 0");
  if (!(proximal_weight > 0.0)) return fail("proximal_weight must be > 0");
  if (!(proximal_step_tolerance > 0.0)) return fail("proximal_step_tolerance must be > 0");
  if (max_proximal_iterations < 1) return fail("max_proximal_iterations must be >= 1");
  return true;
}

}  // namespace overtake::qp

namespace overtake::qp {

bool SparseQpSettings::IsValid(std::string* why) const {
  if (!base.IsValid(why)) return false;
  auto fail = [why](const char* text) {
    if (why != nullptr) *why = text;
    return false;
  };
  if (!(regularization > 0.0)) return fail("regularization must be > 0");
  if (!(refinement_tolerance > 0.0)) return fail("refinement_tolerance must be > 0");
  if (max_refinement_steps < 1) return fail("max_refinement_steps must be >= 1");
  if (!(pd_pivot_tolerance > 0.0)) return fail("pd_pivot_tolerance must be > 0");
  return true;
}

}  // namespace overtake::qp
