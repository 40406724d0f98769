// The MI-MPC controller of every CAV: owns the backend and, per CAV, the previous plan
// (shifted one step, it is the next period's warm start). The sim loop only calls Decide.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "control/needed_sight.h"
#include "control/safety_shield.h"
#include "control/settings.h"
#include "control/situation.h"
#include "formulation/instance.h"
#include "formulation/plan.h"
#include "solvers/backend.h"
#include "solvers/solution.h"

namespace overtake::control {

// Who decided a period when the backend returned no plan (names in sim/choices.h; the values
// are solves.csv's `fallback` column: 0 none, 1 relaxed, 2 brake, 3 previous).
enum class FallbackKind { kNone, kRelaxed, kBrake, kPrevious };

// Which problem's optimum was applied (candidate_problems.h; kPaper: the paper's instance).
enum class PlanKind { kNone, kPaper, kStay, kPass, kCommitted };

// What happened to the pass at a decision of the safe profile (solves.csv `pass`; kNone for the
// paper's profile, which has no pass problem): the CAV is
// in the oncoming lane; it has no same-direction own-lane leader slower than v̄ - 1 m/s; it
// yields to an overtaker coming towards it (no pass problem); the pass problem was proven
// infeasible, or left without a plan by a limit; it had a plan that did not beat staying by
// control.pass_gain; or its plan was applied.
// (control.pass_rule = contingency: the pass plan's first step left no safe exit.)
enum class PassOutcome { kNone, kInOncomingLane, kNoSlowerLeader, kYield, kInfeasible, kUnsolved, kNotChosen, kNoExit,
                         kApplied };

struct Decision {
  double target_speed = 0.0;  // speed to reach at the end of the period (u(1)), m/s
  int target_lane = 0;        // lane for the period (D(1)), in the CAV's frame
  FallbackKind fallback = FallbackKind::kNone;  // kNone: a backend's plan
  PlanKind plan = PlanKind::kNone;              // the problem whose plan was applied
  solvers::Solution solution;                   // the solve of the problem applied (or of the paper's instance)
  std::optional<solvers::Solution> relaxed_solution;  // the fallback's re-solve, when run
  // Safe profile: the time of every candidate solve of the period, in order (the applied
  // one among them); empty for the paper's profile, whose only solve is `solution`.
  std::vector<double> candidate_solve_ms;
  std::vector<double> candidate_cpu_ms;  // their CPU times (Solution::cpu_time_ms), same order
  ShieldOutcome shield;         // what the safety shield changed (safe profile)
  PassOutcome pass = PassOutcome::kNone;  // safe profile: what happened to the pass
  bool seeks_sight = false;               // control.seek_sight: the stay problem had the sight-seeking cap
  bool contingent = false;                // control.pass_rule = contingency: the exit plan of a nominal pass was applied
};

// Whether `situation` has a same-direction own-lane leader slower than v̄ - 1 m/s (one that holds
// the ego below the limit: the decisions at which a pass is the question).
bool BehindSlowerLeader(const Situation& situation);

// control.seek_sight: the cap on u(1) that moves the front-to-front gap z to the leader towards
// z* = situation.full_view_gap: v_leader + gain (z - z*), but never below v0 - stay_decel Ts / 2
// (half the stay-and-brake plan's first step, so the stay problem keeps that plan feasible).
double SightSeekingCap(const Situation& situation, const ControlSettings& settings);

// When a solve returns no plan, the fallback runs in three stages:
//  0. (control.fallback_previous_plan) the CAV's previous plan shifted by one period
//     (ShiftPlan), when it still passes the feasibility check on (C1)-(C4) of one of the
//     period's problems: a failed or timed-out solve then does not discard a plan that is
//     still safe (the MPC's tail; an exact backend's `infeasible` leaves no such plan);
//  1. re-solve with every margin (M0, Mv, Ma, Ml) scaled by fallback_margin_scale (0: skip);
//     its plan's D(1) and u(1) are applied, u(1) capped at v0 when it stays in the own lane
//     (a relaxed plan must not close in on the vehicle whose margin it could not keep);
//  2. otherwise the braking rule below.
// The braking rule:
//   speed: brake at the fallback rate b, u = max(0, v0 - b Ts), or at |A_min| when a vehicle
//   ahead in the current lane is closer than ŝp(0) - s0 < Lp + mp(1) + v0²/(2b) - v̂p(0)²/(2|A_min|);
//   lane: in the own lane stay; in the oncoming lane return at once when every own-lane
//   vehicle leaves a bumper gap at the CAV's side: ŝp(0) - Lp - s0 >= g ahead, or
//   s0 - Le - ŝp(0) >= g + max(0, v̂p(0) - v0)² / (2 b) behind (the follower can brake),
//   g = fallback_return_gap; else stay and brake.
Decision FallbackDecision(const formulation::Instance& instance, const ControlSettings& settings);

// The wall time of every solve of one decision, ms: the candidate solves (safe profile) or
// the one solve (paper's), plus the fallback's re-solve; what the control budget sees.
double PeriodSolveMs(const Decision& decision);
// The same sum over the solves' CPU times (Solution::cpu_time_ms): what the solver itself took,
// whatever else ran on the machine.
double PeriodCpuMs(const Decision& decision);

// What a CAV broadcasts for `decision` made at `time` (v2v.share_plans, shared_plans.h): the
// applied plan, its u(1) the target speed the shield left (a speed cap lowers it); a
// retraction when no backend plan was applied as planned (a fallback, or a lane change the
// shield vetoed), or when the plan applied is a contingency pass's exit plan (the CAV means to
// go on as the nominal plan does, so neither plan says where it will be), so that its receivers
// predict it by regression.
SharedPlan PlanToShare(const VehicleState& cav, const Decision& decision, double dt, double time);

// The previous plan shifted by one period: u(2..H), u(H) repeated; the same for lanes.
formulation::Plan ShiftPlan(const formulation::Plan& plan);

class Controller {
 public:
  // `cav`: the speed of unseen vehicles (safe profile's sight distance, candidate_problems.h).
  Controller(std::unique_ptr<solvers::Backend> backend, ControlSettings settings, CavSettings cav = {});

  // The decision of settings.profile: kPaper solves the paper's instance (as Decide below);
  // kSafe solves the candidate problems of the CAV's lane, applies the best plan, falls back
  // on the paper's instance and the fallbacks, and passes the result through the shield.
  Decision Decide(const std::string& cav, const Situation& situation);
  // The paper's controller: solves the CAV's instance (time limit, warm start) and returns
  // u(1), D(1); on no plan, the two-stage fallback (and the CAV's previous plan is dropped).
  Decision Decide(const std::string& cav, const formulation::Instance& instance);
  // The sight the pass of `situation` needs (needed_sight.h), by the controller's backend: no
  // warm start, no observer, no CAV's previous plan touched, so the decisions stay as they are.
  std::optional<NeededSight> MeasureNeededSight(const Situation& situation) {
    return control::MeasureNeededSight(situation, settings_, cav_, *backend_);
  }
  // Forgets a CAV that left the road.
  void Forget(const std::string& cav) {
    previous_.erase(cav);
    oncoming_periods_.erase(cav);
    pass_leader_.erase(cav);
  }

  std::string_view backend_name() const { return backend_->name(); }

  // Called before every backend solve with the CAV, the problem's name ("paper", "stay",
  // "pass", "committed", or "relaxed" for the fallback's re-solve) and the instance: what
  // `overtake simulate --dump-instances` writes, so that a dumped set holds every problem the
  // closed loop really solves.
  using SolveObserver =
      std::function<void(const std::string& cav, std::string_view problem, const formulation::Instance& instance)>;
  void ObserveSolves(SolveObserver observer) { observer_ = std::move(observer); }

 private:
  // Solves problem `problem` (its name for the observer) warm-started from the CAV's shifted
  // previous plan when it fits.
  solvers::Solution Solve(const std::string& cav, std::string_view problem, const formulation::Instance& instance);
  // The decision of a solution with a plan; remembers the plan for the next warm start.
  Decision Apply(const std::string& cav, solvers::Solution solution, PlanKind kind);
  // The period's problems that the previous plan may still solve (fallback stage 0), in order.
  using Problems = std::vector<std::pair<PlanKind, const formulation::Instance*>>;
  // The fallback on `instance` after `failed` had no plan: stage 0 on `problems`, then 1 and 2.
  Decision Fallback(const std::string& cav, const Problems& problems, const formulation::Instance& instance,
                    solvers::Solution failed);
  // Fallback stage 0: the CAV's previous plan shifted, applied when feasible for one of `problems`.
  std::optional<Decision> FollowPrevious(const std::string& cav, const Problems& problems);
  Decision DecideSafe(const std::string& cav, const Situation& situation);
  struct SafePeriod;
  // A solve of the period `p` (its times kept for the decision).
  solvers::Solution SolveIn(SafePeriod& p, const std::string& cav, std::string_view problem,
                            const formulation::Instance& instance);
  // The candidate problems of a CAV in its own lane, or in the oncoming lane, solved and chosen.
  void DecideOwnLane(SafePeriod& p, const std::string& cav, const Situation& situation);
  void DecideOncomingLane(SafePeriod& p, const std::string& cav, const Situation& situation);
  // Contingency (contingency.h): solves the worst-case problem one step after `nominal`'s first
  // step; when the exit plan it gives is feasible for the worst case, chooses `nominal` with it.
  bool TryExit(SafePeriod& p, const std::string& cav, const Situation& situation, const solvers::Solution& nominal);
  // control.complete_margin_scale < 1: when `committed` returns behind the leader the pass
  // started behind (an abort), chooses the completing problem's plan (candidate_problems.h)
  // instead, when it has one.
  bool TryCompleting(SafePeriod& p, const std::string& cav, const Situation& situation,
                     const solvers::Solution& committed);

  std::unique_ptr<solvers::Backend> backend_;
  ControlSettings settings_;
  CavSettings cav_;
  std::map<std::string, formulation::Plan> previous_;
  // Consecutive decisions each CAV has made in the oncoming lane (control.return_deadline).
  std::map<std::string, int> oncoming_periods_;
  // The own-lane leader each CAV started its pass behind (control.complete_margin_scale).
  std::map<std::string, std::string> pass_leader_;
  SolveObserver observer_;
};

}  // namespace overtake::control
