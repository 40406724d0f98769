// After a first Solve at a given size, warm-started Solve calls do not touch the heap.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "tests/qp/qp_test_support.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace overtake::qp::testing {
namespace {

TEST(ActiveSetSolver, WarmSolvesDoNotAllocate) {
  for (const double smooth : {0.0, 0.5}) {
    const QpProblem full = MpcProblem(20, smooth, 6, 11);
    QpProblem parent = full;
    for (int r = 20; r < full.num_rows(); r += 2) parent.row_lower(r) = -kInfinity, parent.row_upper(r) = kInfinity;
    ActiveSetSolver solver;
    const WorkingSet parent_set = solver.Solve(parent).working_set;
    solver.Solve(full, &parent_set);  // sizes every workspace
    const long before = g_allocations.load();
    for (int repeat = 0; repeat < 10; ++repeat) {
      ASSERT_EQ(solver.Solve(full, &parent_set).status, QpStatus::kOptimal);
      ASSERT_EQ(solver.Solve(parent).status, QpStatus::kOptimal);
    }
    EXPECT_EQ(g_allocations.load() - before, 0) << "smooth " << smooth;
  }
}

}  // namespace
}  // namespace overtake::qp::testing
