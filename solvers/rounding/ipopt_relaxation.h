// The relaxation engine of `ipopt-round`: overtake::nlp::SolveWithIpopt (Ipopt's TNLP with
// exact constant derivatives) mapped onto RelaxationResult.
#pragma once

#include "solvers/nlp/ipopt_qp.h"
#include "solvers/rounding/relaxation.h"

namespace overtake::rounding {

// `settings` without wall/CPU limits: those come from the budget of each solve (the smaller wins).
RelaxationEngine MakeIpoptEngine(const nlp::IpoptQpSettings& settings);

}  // namespace overtake::rounding
