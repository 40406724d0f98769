#include "control/controller.h"

#include <algorithm>

#include "control/candidate_problems.h"
#include "control/contingency.h"
#include "control/needed_sight.h"
#include "control/virtual_obstacles.h"
#include "formulation/feasibility.h"

namespace overtake::control {

Decision FallbackDecision(const formulation::Instance& in, const ControlSettings& settings) {
  Decision d;
  d.fallback = FallbackKind::kBrake;
  // Brake at the fallback rate, or at the full rate |A_min| when a vehicle ahead in the
  // current lane is already inside its clearance Lp + mp(1).
  double decel = settings.fallback_decel;
  for (int p = 0; p < static_cast<int>(in.vehicles.size()); ++p) {
    const formulation::Vehicle& v = in.vehicles[p];
    const double z = v.s[0] - in.ego.s;
    // Full braking when braking at b would not stop before the vehicle's predicted stop:
    // gap < Clearance + v0²/(2b) - v̂p(0)²/(2|A_min|).
    const double need = in.Clearance(p, 1) + in.ego.v * in.ego.v / (2 * settings.fallback_decel) -
                        v.v[0] * v.v[0] / (2 * -in.limits.a_min);
    if (v.lane == in.ego.lane && z >= 0 && z < need) decel = std::max(decel, -in.limits.a_min);
  }
  d.target_speed = std::max(0.0, in.ego.v - decel * in.dt);
  d.target_lane = in.ego.lane;
  if (in.ego.lane == formulation::kOncomingLane) {
    bool free = true;
    for (const formulation::Vehicle& p : in.vehicles) {
      if (p.lane != formulation::kOwnLane) continue;
      const double ahead = p.s[0] - p.length - in.ego.s;  // gap to p's rear when p is ahead
      const double behind = in.ego.s - in.ego.length - p.s[0];
      // A follower needs its braking distance on top: gap >= g + max(0, v̂p(0) - v0)² / (2 b).
      const double closing = std::max(0.0, p.v[0] - in.ego.v);
      const double need_behind = settings.fallback_return_gap + closing * closing / (2 * settings.fallback_decel);
      // The CAV needs its own braking distance to a slower leader: ahead >= g + max(0, v0 - v̂p(0))² / (2 |A_min|).
      const double approach = std::max(0.0, in.ego.v - p.v[0]);
      const double need_ahead = settings.fallback_return_gap + approach * approach / (2 * -in.limits.a_min);
      if (ahead < need_ahead && behind < need_behind) free = false;
    }
    if (free) d.target_lane = formulation::kOwnLane;
  }
  return d;
}

namespace {

// Σ over the decision's solves of one time field: the candidates' `candidates` (safe profile)
// or the one solve's, plus the fallback's re-solve.
double PeriodSum(const Decision& d, const std::vector<double>& candidates, double solvers::Solution::*time) {
  double ms = candidates.empty() ? d.solution.*time : 0.0;
  for (double x : candidates) ms += x;
  if (d.relaxed_solution) ms += (*d.relaxed_solution).*time;
  return ms;
}

}  // namespace

double PeriodSolveMs(const Decision& d) {
  return PeriodSum(d, d.candidate_solve_ms, &solvers::Solution::solve_time_ms);
}

double PeriodCpuMs(const Decision& d) { return PeriodSum(d, d.candidate_cpu_ms, &solvers::Solution::cpu_time_ms); }

SharedPlan PlanToShare(const VehicleState& cav, const Decision& d, double dt, double time) {
  const formulation::Plan& plan = d.solution.plan;
  if (d.plan == PlanKind::kNone || d.fallback != FallbackKind::kNone || d.shield.change_vetoed || d.contingent ||
      plan.u.empty()) {
    SharedPlan retraction;
    retraction.sender = cav.id;
    retraction.time = time;
    retraction.dt = dt;
    retraction.dir = cav.dir;
    return retraction;
  }
  std::vector<double> u = plan.u;
  u.front() = d.target_speed;
  return EncodePlan(cav, u, plan.lane, dt, time);
}

formulation::Plan ShiftPlan(const formulation::Plan& plan) {
  formulation::Plan out = plan;
  if (plan.u.size() >= 2) {
    std::rotate(out.u.begin(), out.u.begin() + 1, out.u.end());
    out.u.back() = plan.u.back();
  }
  if (plan.lane.size() >= 2) {
    std::rotate(out.lane.begin(), out.lane.begin() + 1, out.lane.end());
    out.lane.back() = plan.lane.back();
  }
  return out;
}

Controller::Controller(std::unique_ptr<solvers::Backend> backend, ControlSettings settings, CavSettings cav)
    : backend_(std::move(backend)), settings_(settings), cav_(cav) {}

solvers::Solution Controller::Solve(const std::string& cav, std::string_view problem,
                                    const formulation::Instance& instance) {
  if (observer_) observer_(cav, problem, instance);
  solvers::SolveOptions options;
  options.time_limit_ms = settings_.time_limit_ms;
  formulation::Plan warm;
  auto it = previous_.find(cav);
  if (settings_.warm_start && it != previous_.end() && static_cast<int>(it->second.u.size()) == instance.horizon) {
    warm = ShiftPlan(it->second);
    options.warm_start = &warm;
  }
  return backend_->Solve(instance, options);
}

Decision Controller::Apply(const std::string& cav, solvers::Solution solution, PlanKind kind) {
  Decision d;
  d.target_speed = solution.plan.u.front();
  d.target_lane = solution.plan.lane.front();
  d.plan = kind;
  previous_[cav] = solution.plan;
  d.solution = std::move(solution);
  return d;
}

namespace {

bool Planned(const solvers::Solution& s) { return solvers::HasPlan(s.status) && !s.plan.u.empty(); }

}  // namespace

Decision Controller::Decide(const std::string& cav, const formulation::Instance& instance) {
  solvers::Solution solution = Solve(cav, "paper", instance);
  if (Planned(solution)) return Apply(cav, std::move(solution), PlanKind::kPaper);
  return Fallback(cav, {{PlanKind::kPaper, &instance}}, instance, std::move(solution));
}

std::optional<Decision> Controller::FollowPrevious(const std::string& cav, const Problems& problems) {
  auto it = previous_.find(cav);
  if (!settings_.fallback_previous_plan || it == previous_.end()) return std::nullopt;
  const formulation::Plan shifted = ShiftPlan(it->second);
  for (const auto& [kind, instance] : problems) {
    if (static_cast<int>(shifted.u.size()) != instance->horizon) continue;
    if (!formulation::CheckFeasibility(*instance, shifted).feasible) continue;
    Decision d;
    d.fallback = FallbackKind::kPrevious;
    d.plan = kind;
    d.target_speed = shifted.u.front();
    d.target_lane = shifted.lane.front();
    it->second = shifted;  // the next period shifts it again, or warm-starts from it
    return d;
  }
  return std::nullopt;
}

Decision Controller::Fallback(const std::string& cav, const Problems& problems, const formulation::Instance& instance,
                              solvers::Solution failed) {
  if (std::optional<Decision> tail = FollowPrevious(cav, problems)) {
    tail->solution = std::move(failed);
    return std::move(*tail);
  }
  previous_.erase(cav);
  Decision d;
  // Fallback stage 1: the same problem with every margin scaled by fallback_margin_scale.
  if (settings_.fallback_margin_scale > 0) {
    formulation::Instance relaxed = instance;
    relaxed.margins.nominal *= settings_.fallback_margin_scale;
    relaxed.margins.velocity *= settings_.fallback_margin_scale;
    relaxed.margins.accel *= settings_.fallback_margin_scale;
    relaxed.margins.lane *= settings_.fallback_margin_scale;
    if (observer_) observer_(cav, "relaxed", relaxed);
    solvers::SolveOptions cold;
    cold.time_limit_ms = settings_.time_limit_ms;
    solvers::Solution second = backend_->Solve(relaxed, cold);
    if (Planned(second)) {
      d.fallback = FallbackKind::kRelaxed;
      d.target_lane = second.plan.lane.front();
      // Staying in the own lane, the relaxed plan must not close in further: u(1) <= v0.
      d.target_speed = instance.ego.lane == formulation::kOwnLane && d.target_lane == formulation::kOwnLane
                           ? std::min(second.plan.u.front(), instance.ego.v)
                           : second.plan.u.front();
      d.relaxed_solution = std::move(second);
      d.solution = std::move(failed);
      return d;
    }
    d.relaxed_solution = std::move(second);
  }
  // Fallback stage 2: the braking rule.
  Decision f = FallbackDecision(instance, settings_);
  f.relaxed_solution = std::move(d.relaxed_solution);
  f.solution = std::move(failed);
  return f;
}

Decision Controller::Decide(const std::string& cav, const Situation& situation) {
  if (settings_.profile == Profile::kPaper) return Decide(cav, situation.instance);
  Decision d = DecideSafe(cav, situation);
  d.shield = ApplySafetyShield(situation, settings_, cav_.unseen_speed, d.target_speed, d.target_lane);
  return d;
}

bool BehindSlowerLeader(const Situation& s) {
  const Selected* leader = OwnLaneLeader(s);
  return leader && leader->track.state.speed < s.instance.limits.v_max - 1.0;
}

double SightSeekingCap(const Situation& s, const ControlSettings& settings) {
  const Selected* leader = OwnLaneLeader(s);
  const double floor = std::max(0.0, s.ego.speed - settings.stay_decel * settings.period / 2);
  if (!leader) return std::max(floor, s.instance.limits.v_max);
  const double cap = leader->track.state.speed + settings.seek_sight_gain * (leader->z - s.full_view_gap);
  return std::max(floor, cap);
}


// One period of the safe profile: the problems built (kept here, so that `problems` may point
// at them for fallback stage 0), the chosen solution and what happened to the pass.
struct Controller::SafePeriod {
  std::optional<OwnLaneProblems> own;
  std::optional<formulation::Instance> committed, nominal, exit, completing;
  Problems problems;
  std::optional<solvers::Solution> chosen;
  PlanKind kind = PlanKind::kNone;
  PassOutcome pass = PassOutcome::kInOncomingLane;
  bool seeks_sight = false, contingent = false;
  std::vector<double> times, cpu_times;
};

solvers::Solution Controller::SolveIn(SafePeriod& p, const std::string& cav, std::string_view problem,
                                      const formulation::Instance& instance) {
  solvers::Solution solution = Solve(cav, problem, instance);
  p.times.push_back(solution.solve_time_ms);
  p.cpu_times.push_back(solution.cpu_time_ms);
  return solution;
}

bool Controller::TryExit(SafePeriod& p, const std::string& cav, const Situation& s, const solvers::Solution& nominal) {
  p.exit = WorstCaseProblem(s, settings_, cav_);
  const formulation::Plan& n = nominal.plan;
  const solvers::Solution exit = SolveIn(p, cav, "exit", AfterFirstStep(*p.exit, n.u.front(), n.lane.front()));
  std::optional<formulation::Plan> plan = ExitPlan(*p.exit, n, exit);
  if (!plan) return false;
  // The nominal plan's solve, carrying the exit plan: its first step is applied, and the exit
  // plan is what the next period's fallback stage 0 shifts (a safe continuation).
  solvers::Solution chosen = nominal;
  chosen.plan = std::move(*plan);
  p.chosen = std::move(chosen);
  p.contingent = true;
  return true;
}

void Controller::DecideOwnLane(SafePeriod& p, const std::string& cav, const Situation& s) {
  oncoming_periods_.erase(cav);
  const bool contingency = settings_.pass_rule == PassRule::kContingency;
  p.own = OwnLaneProblemsOf(s, settings_, cav_);
  OwnLaneProblems& own = *p.own;
  std::optional<solvers::Solution> pass;
  if (own.pass && contingency) {
    p.nominal = NominalProblem(s, settings_, cav_);
    pass = SolveIn(p, cav, "pass_nominal", *p.nominal);
  } else if (own.pass) {
    pass = SolveIn(p, cav, "pass", *own.pass);
  }
  // Sight-seeking: a pass that only the sight stops (infeasible now, feasible with the whole
  // road seen) makes the stay problem open the gap to where the own sensor sees farthest.
  if (settings_.seek_sight && !contingency && pass && pass->status == solvers::Status::kInfeasible &&
      s.oncoming_sight < s.frame.ToRoadEnd(s.ego.x)) {
    const std::optional<formulation::Instance> seeing =
        PassProblemWithSight(s, s.frame.ToRoadEnd(s.ego.x), settings_, cav_);
    p.seeks_sight = seeing && Planned(SolveIn(p, cav, "pass_seeing", *seeing));
    if (p.seeks_sight) CapFirstSpeed(own.stay, SightSeekingCap(s, settings_), kSightSeekingCapId);
  }
  p.problems.emplace_back(PlanKind::kStay, &own.stay);
  solvers::Solution stay = SolveIn(p, cav, "stay", own.stay);
  if (!BehindSlowerLeader(s)) p.pass = PassOutcome::kNoSlowerLeader;
  else if (!pass) p.pass = PassOutcome::kYield;
  else if (!Planned(*pass))
    p.pass = pass->status == solvers::Status::kInfeasible ? PassOutcome::kInfeasible : PassOutcome::kUnsolved;
  else p.pass = PassOutcome::kNotChosen;
  const bool better = pass && Planned(*pass) && (!Planned(stay) || pass->objective < stay.objective - settings_.pass_gain);
  if (better && !contingency) {
    p.problems.emplace_back(PlanKind::kPass, &*own.pass);
    p.chosen = std::move(*pass);
  }
  // Contingency: the nominal pass is taken through the exit plan that shares its first step.
  if (better && contingency && !TryExit(p, cav, s, *pass)) p.pass = PassOutcome::kNoExit;
  if (p.exit) p.problems.emplace_back(PlanKind::kPass, &*p.exit);
  if (p.chosen) {
    p.kind = PlanKind::kPass;
    if (p.pass != PassOutcome::kNoSlowerLeader) p.pass = PassOutcome::kApplied;
    if (const Selected* leader = OwnLaneLeader(s)) pass_leader_[cav] = leader->track.state.id;
  } else if (Planned(stay)) {
    p.chosen = std::move(stay), p.kind = PlanKind::kStay;
  }
}

void Controller::DecideOncomingLane(SafePeriod& p, const std::string& cav, const Situation& s) {
  p.committed = CommittedProblem(s, settings_, cav_);
  p.problems.emplace_back(PlanKind::kCommitted, &*p.committed);
  const int periods = ++oncoming_periods_[cav];  // this decision included
  // The return deadline: the plan the pass started on, periods ago, is back in the own lane at
  // its step H, which is this period's step H - periods (at least 1).
  if (settings_.return_deadline) {
    formulation::Instance due = *p.committed;
    const int step = std::max(1, due.horizon - periods);
    CloseOncomingLane(due, step, due.horizon, kReturnWallId);
    solvers::Solution back = SolveIn(p, cav, "committed_deadline", due);
    if (Planned(back)) {
      p.chosen = std::move(back), p.kind = PlanKind::kCommitted;
      return;
    }
  }
  // Contingency: go on as the nominal plan does while its first step leaves a safe exit.
  if (settings_.pass_rule == PassRule::kContingency) {
    p.nominal = NominalProblem(s, settings_, cav_);
    const solvers::Solution nominal = SolveIn(p, cav, "committed_nominal", *p.nominal);
    if (Planned(nominal) && nominal.plan.lane.front() == formulation::kOncomingLane && TryExit(p, cav, s, nominal)) {
      p.kind = PlanKind::kCommitted;
      return;
    }
  }
  solvers::Solution committed = SolveIn(p, cav, "committed", *p.committed);
  if (!Planned(committed)) return;
  if (settings_.complete_margin_scale < 1 && TryCompleting(p, cav, s, committed)) return;
  p.chosen = std::move(committed), p.kind = PlanKind::kCommitted;
}

bool Controller::TryCompleting(SafePeriod& p, const std::string& cav, const Situation& s,
                               const solvers::Solution& committed) {
  const Selected* leader = OwnLaneLeader(s);
  auto started = pass_leader_.find(cav);
  if (!leader || started == pass_leader_.end() || leader->track.state.id != started->second) return false;
  const int index = static_cast<int>(leader - s.selected.data());
  // Back ahead of that leader at H already: no abort to replace.
  if (formulation::EgoPositions(*p.committed, committed.plan.u).back() >= p.committed->vehicles[index].s.back())
    return false;
  p.completing = CompletingProblem(s, settings_, cav_, index);
  solvers::Solution completing = SolveIn(p, cav, "completing", *p.completing);
  if (!Planned(completing)) return false;
  p.problems.emplace_back(PlanKind::kCommitted, &*p.completing);
  p.chosen = std::move(completing), p.kind = PlanKind::kCommitted;
  return true;
}

Decision Controller::DecideSafe(const std::string& cav, const Situation& s) {
  SafePeriod p;
  if (s.instance.ego.lane == formulation::kOwnLane) DecideOwnLane(p, cav, s);
  else DecideOncomingLane(p, cav, s);
  solvers::Solution paper;
  if (!p.chosen) {
    paper = SolveIn(p, cav, "paper", s.instance);
    if (Planned(paper)) p.chosen = std::move(paper), p.kind = PlanKind::kPaper;
  }
  p.problems.emplace_back(PlanKind::kPaper, &s.instance);
  Decision d = p.chosen ? Apply(cav, std::move(*p.chosen), p.kind) : Fallback(cav, p.problems, s.instance, std::move(paper));
  d.seeks_sight = p.seeks_sight;
  d.contingent = p.contingent;
  d.candidate_solve_ms = std::move(p.times);
  d.candidate_cpu_ms = std::move(p.cpu_times);
  d.pass = p.pass;
  return d;
}

}  // namespace overtake::control
