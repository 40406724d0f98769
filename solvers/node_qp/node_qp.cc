#include "solvers/node_qp/node_qp.h"

#include "solvers/node_qp/dense_node_qp.h"
#include "solvers/node_qp/sparse_node_qp.h"

namespace overtake::solvers {

NodeQp::NodeQp(const formulation::Instance& instance) : positions_(formulation::BuildCondensedModel(instance)) {}

QpPath ResolveQpPath(QpPath path, int horizon) {
  if (path != QpPath::kAuto) return path;
  return horizon >= kSparseFromHorizon ? QpPath::kSparse : QpPath::kDense;
}

SettingField QpPathField(QpPath* target) {
  return {"qp", "node QP path: dense (condensed, Eigen) | sparse (states, CHOLMOD) | auto (dense below the crossover horizon)",
          config::ErasedChoice(target)};
}

std::unique_ptr<NodeQp> MakeNodeQp(QpPath path, const formulation::Instance& instance, int extra_rows) {
  if (ResolveQpPath(path, instance.horizon) == QpPath::kSparse)
    return std::make_unique<SparseNodeQp>(instance, extra_rows);
  return std::make_unique<DenseNodeQp>(instance, extra_rows);
}

}  // namespace overtake::solvers
