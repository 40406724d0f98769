// Unit tests of the relaxation-rounding pipeline and its two backends: statuses, the
// relaxation bound against the exact optimum, each repair step (through fake engines),
// and failure handling (iteration limit 1, time limit ~0, NaN, exceptions in settings).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "formulation/big_m.h"
#include "formulation/feasibility.h"
#include "formulation/reachable_set.h"
#include "solvers/nlp/ipopt_qp.h"
#include "solvers/qp/dual_bound.h"
#include "solvers/registry.h"
#include "solvers/rounding/ipopt_relaxation.h"
#include "solvers/rounding/nlopt_relaxation.h"
#include "solvers/rounding/pipeline_steps.h"
#include "solvers/rounding/relaxation_rounding.h"
#include "tests/support/random_instance.h"
#include "tests/support/scaling_scenes.h"
#include "tests/support/scenes.h"

namespace overtake::rounding {
namespace {

using formulation::Instance;
using solvers::Status;
namespace ts = overtake::test_support;

const std::vector<std::string> kBackends = {"ipopt-round", "nlopt-round"};

double Tolerance(double optimum) { return 1e-6 + 1e-6 * std::abs(optimum); }

// The exact reference: bnb (registered by the lead).
solvers::Solution Exact(const Instance& instance) {
  return solvers::Create("bnb", {{"time_limit_ms", "20000"}})->Solve(instance);
}

// A rounding backend whose statuses do not depend on the machine's load: its 500 ms default
// time limit, on a loaded 2-core machine, turned a `no_solution` into `time_limit`.
std::unique_ptr<solvers::Backend> Unhurried(const std::string& backend) {
  return solvers::Create(backend, {{"time_limit_ms", "20000"}});
}

// Checks what every solve of a rounding backend must satisfy, against the exact result.
void ExpectHonest(const solvers::Solution& s, const solvers::Solution& exact, const Instance& instance,
                  const std::string& what) {
  SCOPED_TRACE(what + ": " + s.BriefReport());
  EXPECT_FALSE(s.exact);
  EXPECT_NE(s.status, Status::kInfeasible) << "a heuristic never claims infeasibility";
  EXPECT_NE(s.status, Status::kOptimal);
  EXPECT_NE(s.status, Status::kError);
  if (solvers::HasPlan(s.status)) {
    EXPECT_TRUE(formulation::CheckFeasibility(instance, s.plan).feasible);
    if (s.bound) {
      EXPECT_LE(*s.bound, s.objective + Tolerance(s.objective));
    }
  }
  if (exact.status == Status::kOptimal && s.bound) {
    EXPECT_LE(*s.bound, exact.objective + Tolerance(exact.objective));
  }
  if (exact.status == Status::kInfeasible) {
    EXPECT_FALSE(solvers::HasPlan(s.status));
  }
  if (exact.status == Status::kOptimal && solvers::HasPlan(s.status)) {
    EXPECT_GE(s.objective, exact.objective - Tolerance(exact.objective));
  }
}

TEST(RoundingBackends, AreRegisteredCaseInsensitivelyAndHeuristic) {
  for (const char* name : {"ipopt-round", "IPOPT-Round", "nlopt-round", "NLOPT-ROUND"}) {
    auto backend = solvers::Create(name);
    ASSERT_NE(backend, nullptr);
    EXPECT_FALSE(backend->IsExact(ts::EmptyRoad()));
  }
  EXPECT_EQ(solvers::CanonicalBackendName("Ipopt-Round"), "ipopt-round");
}

TEST(RoundingBackends, RejectBadSettingsNamingTheKey) {
  auto expect_error = [](const std::string& backend, const std::string& key, const std::string& value) {
    try {
      solvers::Create(backend, {{key, value}});
      ADD_FAILURE() << backend << "." << key << " = " << value << " accepted";
    } catch (const solvers::SettingsError& e) {
      EXPECT_NE(std::string(e.what()).find("solver." + backend + "." + key), std::string::npos) << e.what();
    }
  };
  for (const std::string& b : kBackends) {
    expect_error(b, "threshold", "0");
    expect_error(b, "threshold", "1.5");
    expect_error(b, "time_limit_ms", "-1");
    expect_error(b, "threshold_sweep", "2");  // the old integer code: now a named option
    expect_error(b, "threshold_sweep", "sometimes");
    expect_error(b, "no_such_key", "1");
  }
  expect_error("ipopt-round", "print_level", "13");
  expect_error("ipopt-round", "tolerance", "0");
  expect_error("nlopt-round", "max_evaluations", "0");
  expect_error("nlopt-round", "print_level", "3");
}

TEST(RoundingBackends, ThresholdSweepIsAChoiceWithNamedOptions) {
  for (const std::string& b : kBackends) {
    for (const char* name : {"off", "repair", "always"}) EXPECT_NO_THROW(solvers::Create(b, {{"threshold_sweep", name}}));
    try {
      solvers::Create(b, {{"threshold_sweep", "1"}});
      ADD_FAILURE() << b << ": threshold_sweep = 1 accepted";
    } catch (const solvers::SettingsError& e) {
      // The error names the key and lists every option.
      EXPECT_NE(std::string(e.what()).find("solver." + b + ".threshold_sweep"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("off | repair | always"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("\"1\""), std::string::npos) << e.what();
    }
  }
  // `overtake backends` lists the choice with its default and options.
  for (const solvers::BackendInfo& info : solvers::ListBackends()) {
    if (info.name != "ipopt-round" && info.name != "nlopt-round") continue;
    bool found = false;
    for (const solvers::SettingDescription& s : info.settings) {
      if (s.name != "threshold_sweep") continue;
      found = true;
      EXPECT_EQ(s.type, "choice");
      EXPECT_EQ(s.default_value, "always");
      ASSERT_EQ(s.options.size(), 3u);
      EXPECT_EQ(s.options[0].name, "off");
      EXPECT_EQ(s.options[1].name, "repair");
      EXPECT_FALSE(s.options[2].help.empty());
    }
    EXPECT_TRUE(found) << info.name;
  }
}

TEST(RoundingBackends, EmptyRoadIsSolvedWithATightBound) {
  const Instance instance = ts::EmptyRoad();
  const solvers::Solution exact = Exact(instance);
  ASSERT_EQ(exact.status, Status::kOptimal);
  for (const std::string& b : kBackends) {
    const solvers::Solution s = Unhurried(b)->Solve(instance);
    ExpectHonest(s, exact, instance, b);
    ASSERT_EQ(s.status, Status::kFeasible) << s.message;
    ASSERT_TRUE(s.bound.has_value()) << s.message;
    // No vehicle: the relaxation is the MIQP itself, the polish finds its optimum.
    EXPECT_NEAR(s.objective, exact.objective, 1e-5 * (1 + std::abs(exact.objective))) << b;
    EXPECT_NEAR(*s.bound, exact.objective, 1e-4 * (1 + std::abs(exact.objective))) << b;
  }
}

TEST(RoundingBackends, SceneBoundsNeverExceedTheExactOptimum) {
  for (const Instance& instance : {ts::SlowLeader(), ts::LeaderAndOncoming(), ts::SlowLeader(10)}) {
    const solvers::Solution exact = Exact(instance);
    ASSERT_EQ(exact.status, Status::kOptimal);
    for (const std::string& b : kBackends) {
      const solvers::Solution s = Unhurried(b)->Solve(instance);
      ExpectHonest(s, exact, instance, b);
      EXPECT_EQ(s.status, Status::kFeasible) << b << ": " << s.message;
      EXPECT_TRUE(s.bound.has_value()) << b;
    }
  }
}

TEST(RoundingBackends, InfeasibleInstanceGivesNoSolutionNeverInfeasible) {
  const Instance instance = ts::SqueezedMidOvertake();
  for (const std::string& b : kBackends) {
    const solvers::Solution s = Unhurried(b)->Solve(instance);
    EXPECT_EQ(s.status, Status::kNoSolution) << b << ": " << s.message;
    EXPECT_FALSE(s.message.empty());
  }
}

TEST(RoundingBackends, RandomInstancesAreHonestAgainstBnb) {
  const ts::SceneKind kinds[] = {ts::SceneKind::kTraffic, ts::SceneKind::kTwoLeaders, ts::SceneKind::kDenseOncoming,
                                 ts::SceneKind::kInfeasible};
  int seed = 500;
  for (ts::SceneKind kind : kinds) {
    for (int rep = 0; rep < 2; ++rep, ++seed) {
      ts::RandomInstanceOptions options;
      options.kind = kind;
      const Instance instance = ts::RandomInstance(seed, options);
      const solvers::Solution exact = Exact(instance);
      for (const std::string& b : kBackends) {
        const solvers::Solution s = solvers::Create(b, {{"time_limit_ms", "5000"}})->Solve(instance);
        ExpectHonest(s, exact, instance, b + " seed " + std::to_string(seed) + " " + std::string(ts::ToString(kind)));
      }
    }
  }
}

TEST(RoundingBackends, IterationLimitOfOneIsCleanAndHasNoBound) {
  const Instance instance = ts::LeaderAndOncoming();
  const solvers::Solution exact = Exact(instance);
  const std::pair<std::string, std::string> limits[] = {{"ipopt-round", "max_iterations"},
                                                        {"nlopt-round", "max_evaluations"}};
  for (const auto& [b, key] : limits) {
    const solvers::Solution s = solvers::Create(b, {{key, "1"}})->Solve(instance);
    ExpectHonest(s, exact, instance, b);
    EXPECT_FALSE(s.bound.has_value()) << b << ": no bound from an unconverged relaxation";
    EXPECT_TRUE(s.status == Status::kFeasible || s.status == Status::kTimeLimit) << b << ": " << s.message;
    EXPECT_NE(s.message.find("iteration_limit"), std::string::npos) << s.message;
  }
}

TEST(RoundingBackends, TinyTimeLimitGivesTimeLimit) {
  const Instance instance = ts::LeaderAndOncoming();
  for (const std::string& b : kBackends) {
    solvers::SolveOptions options;
    options.time_limit_ms = 1e-6;
    const solvers::Solution s = solvers::Create(b)->Solve(instance, options);
    EXPECT_EQ(s.status, Status::kTimeLimit) << b << ": " << s.message;
    EXPECT_FALSE(s.bound.has_value());
  }
}

// --- The pipeline with fake relaxation engines -------------------------------------------

// An engine that returns a fixed result, its point cut to the variables of the relaxation it is
// given: u and D come first, and Relax drops the side binaries of vacuous pairs (the fake
// points below set every side binary to 0).
RelaxationEngine FakeEngine(RelaxationResult result) {
  return [result](const formulation::SparseQp& qp, const TimeBudget&) {
    RelaxationResult r = result;
    if (r.x.size() > static_cast<std::size_t>(qp.num_variables)) r.x.resize(qp.num_variables);
    return r;
  };
}

// A relaxed point with D(j) = d for all j, u(j) = v0 and every side binary 0.
RelaxationResult PointWithLanes(const Instance& instance, double d) {
  const formulation::BigMEncoding enc = formulation::EncodeBigM(instance, formulation::ComputeReachableSet(instance));
  RelaxationResult r;
  r.status = RelaxationStatus::kOptimal;
  r.message = "fake";
  r.x.assign(enc.qp.num_variables, 0.0);
  for (int j = 1; j <= instance.horizon; ++j) {
    r.x[enc.UIndex(j)] = std::min(instance.ego.v, instance.limits.v_max);
    r.x[enc.LaneIndex(j)] = d;
  }
  r.objective = enc.qp.Objective(r.x);
  return r;
}

solvers::Solution RunFake(const Instance& instance, const RelaxationResult& result, PipelineSettings settings = {}) {
  const solvers::Deadline deadline(1e9);
  return RunRoundingPipeline(instance, FakeEngine(result), settings, TimeBudget{&deadline, 1e9});
}

// Own lane free, an oncoming vehicle 60 m ahead: the oncoming lane is blocked from step 1.
Instance OncomingBlocked() {
  Instance in = ts::EmptyRoad(20, 15.0);
  in.vehicles.push_back(ts::ConstantSpeedVehicle("onc.near", formulation::kOncomingLane, 60.0, 15.0, 20, 0.5));
  return in;
}

// The ego mid-overtake in the oncoming lane, an oncoming vehicle closing in, the own lane
// free beside it: staying is infeasible, returning at step 1 is feasible.
Instance MustReturn() {
  Instance in = OncomingBlocked();
  in.ego.lane = formulation::kOncomingLane;
  in.vehicles.push_back(ts::ConstantSpeedVehicle("own.behind", formulation::kOwnLane, -40.0, 10.0, 20, 0.5));
  return in;
}

TEST(RoundingPipeline, RepairKeepLaneWhenTheRoundedLanesAreBlocked) {
  const Instance instance = OncomingBlocked();
  const solvers::Solution s = RunFake(instance, PointWithLanes(instance, 1.0));
  ASSERT_EQ(s.status, Status::kFeasible) << s.message;
  EXPECT_NE(s.message.find("repair R2 (keep lane 0)"), std::string::npos) << s.message;
  EXPECT_EQ(s.plan.lane, std::vector<int>(20, 0));
  ASSERT_TRUE(s.stats.rounding.has_value());
  EXPECT_EQ(s.stats.rounding->plan_step, "R2");
  EXPECT_FALSE(s.stats.rounding->threshold.has_value());
  EXPECT_EQ(s.stats.rounding->repairs_tried, std::vector<std::string>{"R2"});
  EXPECT_EQ(s.stats.qps_solved, s.nodes);
  EXPECT_TRUE(formulation::CheckFeasibility(instance, s.plan).feasible);
}

TEST(RoundingPipeline, RepairReturnsToOwnLaneAtTheFirstFeasibleStep) {
  const Instance instance = MustReturn();
  const solvers::Solution s = RunFake(instance, PointWithLanes(instance, 1.0));
  ASSERT_EQ(s.status, Status::kFeasible) << s.message;
  EXPECT_NE(s.message.find("repair R3 (own lane from step 1)"), std::string::npos) << s.message;
  ASSERT_TRUE(s.stats.rounding.has_value());
  EXPECT_EQ(s.stats.rounding->plan_step, "R3");
  EXPECT_EQ(s.stats.rounding->return_step, 1);
  EXPECT_EQ(s.stats.rounding->repairs_tried, (std::vector<std::string>{"R2", "R3"}));
  EXPECT_TRUE(formulation::CheckFeasibility(instance, s.plan).feasible);
}

TEST(RoundingPipeline, WithoutRepairABlockedRoundingIsNoSolution) {
  const Instance instance = OncomingBlocked();
  PipelineSettings settings;
  settings.repair = false;
  const solvers::Solution s = RunFake(instance, PointWithLanes(instance, 1.0), settings);
  EXPECT_EQ(s.status, Status::kNoSolution) << s.message;
  EXPECT_NE(s.message.find("polish QP infeasible"), std::string::npos) << s.message;
  ASSERT_TRUE(s.stats.rounding.has_value());
  EXPECT_TRUE(s.stats.rounding->plan_step.empty());
  EXPECT_TRUE(s.stats.rounding->repairs_tried.empty());
  EXPECT_FALSE(s.stats.first_incumbent_ms.has_value());
}

TEST(RoundingPipeline, ThresholdDecidesTheLanes) {
  const Instance instance = ts::SlowLeader();
  PipelineSettings settings;
  settings.threshold_sweep = ThresholdSweep::kOff;
  settings.threshold = 0.5;
  const solvers::Solution low = RunFake(instance, PointWithLanes(instance, 0.3), settings);
  ASSERT_EQ(low.status, Status::kFeasible) << low.message;
  EXPECT_EQ(low.plan.lane, std::vector<int>(20, 0));
  ASSERT_TRUE(low.stats.rounding.has_value());
  EXPECT_EQ(low.stats.rounding->plan_step, "rounding");
  EXPECT_EQ(low.stats.rounding->threshold, 0.5);
  settings.threshold = 0.25;
  const solvers::Solution high = RunFake(instance, PointWithLanes(instance, 0.3), settings);
  ASSERT_EQ(high.status, Status::kFeasible) << high.message;
  EXPECT_EQ(high.plan.lane, std::vector<int>(20, 1));
  EXPECT_EQ(high.stats.rounding->threshold, 0.25);
}

TEST(RoundingPipeline, EngineFailuresBecomeCleanStatuses) {
  const Instance feasible = ts::SlowLeader();
  const Instance infeasible = ts::SqueezedMidOvertake();
  RelaxationResult failure;
  failure.status = RelaxationStatus::kFailure;
  failure.message = "fake failure";
  RelaxationResult nan = PointWithLanes(feasible, std::numeric_limits<double>::quiet_NaN());
  nan.status = RelaxationStatus::kFailure;
  RelaxationResult limit;
  limit.status = RelaxationStatus::kLimit;
  limit.message = "fake limit";

  // A failed relaxation still gets the repairs (from the instance alone), never a bound.
  for (const RelaxationResult& r : {failure, nan}) {
    const solvers::Solution s = RunFake(feasible, r);
    EXPECT_EQ(s.status, Status::kFeasible) << s.message;
    EXPECT_FALSE(s.bound.has_value());
    EXPECT_NE(s.message.find("relaxation failure"), std::string::npos) << s.message;
  }
  EXPECT_EQ(RunFake(infeasible, failure).status, Status::kError);
  EXPECT_EQ(RunFake(infeasible, limit).status, Status::kTimeLimit);
  RelaxationResult timed_out = limit;
  timed_out.status = RelaxationStatus::kTimeLimit;
  EXPECT_EQ(RunFake(feasible, timed_out).status, Status::kTimeLimit);
}

TEST(RoundingPipeline, BoundOnlyFromAnOptimalRelaxation) {
  const Instance instance = ts::SlowLeader();
  RelaxationResult r = PointWithLanes(instance, 0.0);
  r.status = RelaxationStatus::kLimit;
  EXPECT_FALSE(RunFake(instance, r).bound.has_value());
}

// --- Building blocks ---------------------------------------------------------------------

TEST(DualBound, IsValidForAnyMultipliersAndTightAtIpoptsOptimum) {
  const Instance instance = ts::LeaderAndOncoming();
  const formulation::BigMEncoding enc = formulation::EncodeBigM(instance, formulation::ComputeReachableSet(instance));
  const nlp::IpoptQpResult ipopt = nlp::SolveWithIpopt(enc.qp);
  ASSERT_EQ(ipopt.status, nlp::IpoptQpStatus::kOptimal) << ipopt.message;
  RelaxationResult r;
  r.status = RelaxationStatus::kOptimal;
  r.x = ipopt.x;
  r.row_duals = ipopt.row_duals;
  r.bound_duals = ipopt.bound_duals;
  const std::optional<double> tight = qp::DualBound(enc.qp, r.row_duals, r.bound_duals);
  ASSERT_TRUE(tight.has_value());
  EXPECT_LE(*tight, ipopt.objective + 1e-9);
  EXPECT_GE(*tight, ipopt.objective - 1e-5 * (1 + std::abs(ipopt.objective)));

  // Zero multipliers: the minimum over the bounds alone, a weaker but valid bound.
  RelaxationResult zero = r;
  std::fill(zero.row_duals.begin(), zero.row_duals.end(), 0.0);
  std::fill(zero.bound_duals.begin(), zero.bound_duals.end(), 0.0);
  const std::optional<double> weak = qp::DualBound(enc.qp, zero.row_duals, zero.bound_duals);
  ASSERT_TRUE(weak.has_value());
  EXPECT_LE(*weak, *tight + 1e-9);

  RelaxationResult none = r;
  none.row_duals.clear();
  EXPECT_FALSE(qp::DualBound(enc.qp, none.row_duals, none.bound_duals).has_value());
}

// Relax hands the engine the relaxation without its vacuous pairs (a row with N = 0 holds on
// the reachable set); the result, back in the full layout, is the full relaxation's optimum.
TEST(Relax, DropsVacuousPairsAndKeepsTheFullOptimumAndABound) {
  for (const Instance& instance : {ts::LeaderAndOncoming(), ts::SqueezedMidOvertake(), ts::RandomInstance(7)}) {
    const formulation::ReachableSet reach = formulation::ComputeReachableSet(instance);
    const formulation::BigMEncoding enc = formulation::EncodeBigM(instance, reach);
    const nlp::IpoptQpResult full = nlp::SolveWithIpopt(enc.qp);
    ASSERT_EQ(full.status, nlp::IpoptQpStatus::kOptimal) << full.message;
    int rows_seen = -1;
    const RelaxationEngine ipopt = MakeIpoptEngine({});
    const RelaxationEngine counting = [&](const formulation::SparseQp& qp, const TimeBudget& budget) {
      rows_seen = qp.num_rows;
      return ipopt(qp, budget);
    };
    const solvers::Deadline deadline(1e9);
    const RelaxedPoint relaxed = Relax(instance, enc, counting, TimeBudget{&deadline, 1e9});
    ASSERT_EQ(relaxed.result.status, RelaxationStatus::kOptimal) << relaxed.note;
    EXPECT_LT(rows_seen, enc.qp.num_rows);
    ASSERT_EQ(relaxed.result.x.size(), static_cast<std::size_t>(enc.qp.num_variables));
    EXPECT_LE(enc.qp.MaxViolation(relaxed.result.x), 1e-5);  // Ipopt relaxes bounds by 1e-8 relative
    EXPECT_NEAR(relaxed.result.objective, full.objective, 1e-5 * (1 + std::abs(full.objective)));
    ASSERT_TRUE(relaxed.bound.has_value());
    EXPECT_LE(*relaxed.bound, full.objective + 1e-6);
    EXPECT_GE(*relaxed.bound, full.objective - 1e-4 * (1 + std::abs(full.objective)));
  }
}

TEST(PolishQp, HasOneRowPerActiveDisjunctionPlusC2) {
  const Instance instance = ts::LeaderAndOncoming();
  const std::vector<int> own(20, 0), oncoming(20, 1);
  const formulation::ReachableSet reach = formulation::ComputeReachableSet(instance);
  const std::vector<double> u(20, 15.0);
  EXPECT_EQ(BuildPolishQp(instance, own, RoundSides(instance, reach, own, u, true)).num_rows, 20 + 20);
  EXPECT_EQ(BuildPolishQp(instance, oncoming, RoundSides(instance, reach, oncoming, u, true)).num_rows, 20 + 20);
  EXPECT_EQ(BuildPolishQp(ts::EmptyRoad(), own, Sides{}).num_rows, 20);
}

TEST(RoundSides, FollowTheRelaxedGapAndTheInitialSideInConsistentMode) {
  const Instance instance = ts::SlowLeader();  // leader 40 m ahead at 10 m/s
  const formulation::ReachableSet reach = formulation::ComputeReachableSet(instance);
  const std::vector<int> own(20, 0);
  // A relaxed trajectory at 20 m/s passes the leader: per-step sides flip to "ahead" late.
  const std::vector<double> fast(20, 20.0);
  const Sides per_step = RoundSides(instance, reach, own, fast, false);
  EXPECT_EQ(per_step[0][0], -1);
  EXPECT_EQ(per_step[0][19], 1);
  // Consistent: one run from step 1 in the initial lane, so the step-0 side (behind) holds.
  const Sides consistent = RoundSides(instance, reach, own, fast, true);
  for (int j = 0; j < 20; ++j) EXPECT_EQ(consistent[0][j], -1);
}

TEST(NloptRelaxation, SolvesASmallQpAndReportsBadSettings) {
  // min (x-1)^2 + (y-2)^2  s.t.  x + y <= 2,  0 <= x, y <= 5: optimum (0.5, 1.5), f = 0.5.
  formulation::SparseQp qp;
  qp.num_variables = 2;
  qp.hessian = {{0, 0, 2.0}, {1, 1, 2.0}};
  qp.linear = {-2.0, -4.0};
  qp.constant = 5.0;
  qp.num_rows = 1;
  qp.rows = {{0, 0, 1.0}, {0, 1, 1.0}};
  qp.row_lower = {-std::numeric_limits<double>::infinity()};
  qp.row_upper = {2.0};
  qp.lower = {0.0, 0.0};
  qp.upper = {5.0, 5.0};
  const solvers::Deadline deadline(1e9);
  const RelaxationResult r = SolveWithNlopt(qp, {}, TimeBudget{&deadline, 1e9});
  ASSERT_EQ(r.status, RelaxationStatus::kOptimal) << r.message;
  EXPECT_NEAR(r.x[0], 0.5, 1e-6);
  EXPECT_NEAR(r.x[1], 1.5, 1e-6);
  EXPECT_NEAR(r.objective, 0.5, 1e-8);

  NloptRelaxationSettings bad;
  bad.max_evaluations = 0;
  const RelaxationResult b = SolveWithNlopt(qp, bad, TimeBudget{&deadline, 1e9});
  EXPECT_EQ(b.status, RelaxationStatus::kFailure);
  EXPECT_NE(b.message.find("max_evaluations"), std::string::npos);

  // NaN data: NLopt must not crash or hang.
  formulation::SparseQp broken = qp;
  broken.linear[0] = std::numeric_limits<double>::quiet_NaN();
  const RelaxationResult n = SolveWithNlopt(broken, {}, TimeBudget{&deadline, 1e9});
  EXPECT_NE(n.status, RelaxationStatus::kOptimal) << n.message;
}

// NLopt checks its maxtime only between SLSQP iterations, so a limit is overrun by up to one
// iteration; the objective stops SLSQP when the next evaluation is due past the limit (time so
// far plus the longest interval between evaluations). With a limit of 1.2 times the first
// iteration, SLSQP alone would start a second one; the criterion stops it at the second
// evaluation. Behaviour only: the status, the evaluation count; no wall-time bound.
TEST(NloptRelaxation, StopsBeforeAnEvaluationDuePastTheTimeLimit) {
  const Instance instance = ts::ScalingInstance(ts::ScalingAxis::kHorizonFixedStep, 40, 0);
  const formulation::BigMEncoding enc = formulation::EncodeBigM(instance, formulation::ComputeReachableSet(instance));
  const solvers::Deadline deadline(1e9);
  NloptRelaxationSettings one_iteration;
  one_iteration.max_evaluations = 2;  // the start point and the first iterate
  const double start = deadline.ElapsedMs();
  ASSERT_EQ(SolveWithNlopt(enc.qp, one_iteration, TimeBudget{&deadline, 1e9}).status, RelaxationStatus::kLimit);
  const double first_iteration_ms = deadline.ElapsedMs() - start;
  const RelaxationResult r =
      SolveWithNlopt(enc.qp, {}, TimeBudget{&deadline, deadline.ElapsedMs() + 1.2 * first_iteration_ms});
  EXPECT_EQ(r.status, RelaxationStatus::kTimeLimit) << r.message;
  EXPECT_LE(r.iterations, 2) << r.message;
  EXPECT_FALSE(r.x.empty());

  // Through the backend at H = 80 (SLSQP iterations of 0.1-1 s): status time_limit.
  const Instance long_horizon = ts::ScalingInstance(ts::ScalingAxis::kHorizonFixedStep, 80, 0);
  const solvers::Solution s = solvers::Create("nlopt-round", {{"time_limit_ms", "50"}})->Solve(long_horizon);
  EXPECT_EQ(s.status, Status::kTimeLimit) << s.message;
}

}  // namespace
}  // namespace overtake::rounding
