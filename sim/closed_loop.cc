#include "sim/closed_loop.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>

#include "control/instance_builder.h"
#include "control/selection.h"
#include "formulation/time_grid.h"

namespace overtake::sim {
namespace {

// The controller's backend: `backend` itself, or wrapped in a FaultyBackend (stored in
// `faulty`) when [faults] injects solver faults.
std::unique_ptr<solvers::Backend> WithSolverFaults(std::unique_ptr<solvers::Backend> backend,
                                                   const FaultSettings& faults, FaultyBackend** faulty) {
  if (!faults.InjectsSolverFaults()) return backend;
  auto wrapped = std::make_unique<FaultyBackend>(std::move(backend));
  *faulty = wrapped.get();
  return wrapped;
}

nlohmann::json LinkJson(const control::LinkCounts& c) { return {{"delivered", c.delivered}, {"lost", c.lost}}; }

}  // namespace

ClosedLoop::ClosedLoop(const SimulationSettings& settings, std::unique_ptr<solvers::Backend> backend,
                       SumoWorld& world, RunOutputs& outputs, bool progress)
    : settings_(settings),
      faults_(settings.faults, settings.run.seed ^ 0xD1B54A32D192ED03ULL),
      backend_name_(backend->name()),
      world_(world),
      outputs_(outputs),
      progress_(progress),
      period_steps_(static_cast<int>(formulation::WholePeriods(settings.control.period, settings.run.step))),
      total_steps_(formulation::WholePeriods(settings.run.duration, settings.run.step)),
      trajectory_every_(settings.run.trajectory_interval > 0
                            ? std::max(1L, formulation::WholePeriods(settings.run.trajectory_interval, settings.run.step))
                            : 0),
      demand_(settings.traffic, settings.run.step, settings.run.seed),
      perception_(settings.cav, settings.road.length, settings.road.lane_width, settings.control.period,
                  settings.run.seed ^ 0x9E3779B97F4A7C15ULL),
      controller_(WithSolverFaults(std::move(backend), settings.faults, &faulty_), settings.control, settings.cav),
      events_(settings.road.length),
      metrics_(settings.run.warmup, settings.run.duration, settings.run.step),
      safety_(SafetySettings{settings.run.step}) {
  if (outputs_.dumping())
    controller_.ObserveSolves([this](const std::string& cav, std::string_view problem, const formulation::Instance& instance) {
      outputs_.DumpInstance(period_time_, cav, problem, instance);
    });
}

void ClosedLoop::Run() {
  wall_start_ = last_progress_ = std::chrono::steady_clock::now();
  for (const Insertion& in : ParseScenario(settings_.traffic.scenario)) world_.Insert(in);
  scene_ = world_.ReadScene();
  const bool mpc = control::IsMpcMode(settings_.cav.mode);
  for (long k = 0; k < total_steps_; ++k) {
    if (mpc && k % period_steps_ == 0) ControlPeriod(formulation::StepTime(k, settings_.run.step));
    Step(k);
  }
  events_.Finish(settings_.run.duration);
  WriteClosedAttempts();
  safety_.Finish(settings_.run.duration);
}

void ClosedLoop::WriteClosedAttempts() {
  for (const Attempt& a : events_.TakeClosed())
    outputs_.Attempt(a, metrics_.Measuring(a.start), safety_.ForAttempt(a.cav, a.start, a.end));
}

void ClosedLoop::ControlPeriod(double time) {
  period_time_ = time;
  perception_.Sense(time, scene_);  // sense, and in cooperative mode share over V2V
  intents_.clear();
  for (int index : control::DecisionOrder(scene_, settings_.road.length)) {
    const control::VehicleState& cav = scene_[index];
    const control::Situation situation = Predict(cav, time);
    if (faulty_) faulty_->Arm(faults_.DrawSolverFault());
    const control::Decision decision = controller_.Decide(cav.id, situation);
    perception_.SharePlan(control::PlanToShare(cav, decision, settings_.control.period, time));
    metrics_.OnDecision(backend_name_, decision, metrics_.Measuring(time));
    metrics_.OnPass(decision.pass, situation.oncoming_sight, metrics_.Measuring(time));
    const std::optional<control::NeededSight> needed = SampleNeededSight(situation, decision, metrics_.Measuring(time));
    if (needed) metrics_.OnNeededSight(*needed);
    outputs_.Solve(time, cav, backend_name_, situation, decision, needed);
    Actuate(cav, decision);
  }
  RemoveVehicle();
}

std::optional<control::NeededSight> ClosedLoop::SampleNeededSight(const control::Situation& situation,
                                                                 const control::Decision& decision, bool measured) {
  using control::PassOutcome;
  const int every = settings_.run.sight_needed_every;
  const PassOutcome p = decision.pass;
  const bool question = p == PassOutcome::kInfeasible || p == PassOutcome::kUnsolved || p == PassOutcome::kNotChosen ||
                        p == PassOutcome::kApplied;
  if (every <= 0 || faulty_ || !measured || !question || pass_questions_++ % every != 0) return std::nullopt;
  return controller_.MeasureNeededSight(situation);
}

void ClosedLoop::RemoveVehicle() {
  const std::optional<std::string> id = faults_.DrawRemoval(scene_);
  if (!id) return;
  world_.Remove(*id);
  // No more commands to it; Record forgets it once it is off the road.
  ramps_.erase(*id);
  pending_out_.erase(*id);
}

nlohmann::json ClosedLoop::FaultsJson() const {
  nlohmann::json j = FaultCountsJson(faults_.counts());
  j["v2v_tracks"] = LinkJson(perception_.track_links());
  j["v2v_plans"] = LinkJson(perception_.plan_links());
  j["v2v_delay_periods"] = formulation::WholePeriods(settings_.cav.v2v_delay, settings_.control.period);
  return j;
}

control::Situation ClosedLoop::Predict(const control::VehicleState& cav, double time) {
  control::Situation s;
  s.ego = cav;
  s.frame = control::Frame{cav.dir, settings_.road.length};
  control::Perception::Knowledge known = perception_.Know(cav, time);
  control::ApplyIntents(known.tracks, intents_);
  s.oncoming_sight = known.oncoming_sight;
  s.fast_sight = known.fast_sight;
  s.own_lane_sight = known.own_lane_sight;
  s.full_view_gap = settings_.cav.sensor_range * settings_.cav.half_width / settings_.road.lane_width;
  s.selected = control::SelectVehicles(s.frame, s.frame.S(cav.x), known.tracks, settings_.control.selection);
  control::MarkPlanned(s.selected, known.plans, s.frame, settings_.control.horizon, settings_.control.period);
  s.plans = std::move(known.plans);
  s.own_claim = known.own_claim;
  s.instance = control::BuildInstance(cav, s.frame, s.selected, settings_.control, settings_.cav.accel_horizon,
                                      &s.plans);
  metrics_.OnPrediction(s.selected, metrics_.Measuring(time));
  return s;
}

void ClosedLoop::Actuate(const control::VehicleState& cav, const control::Decision& d) {
  const control::Frame frame{cav.dir, settings_.road.length};
  const control::ControlSettings& ctl = settings_.control;
  if (controlled_.insert(cav.id).second) world_.TakeControl(cav.id);
  const int lane = frame.Lane(cav);
  if (pending_out_.erase(cav.id) && lane == formulation::kOwnLane) ++lane_changes_refused_;
  // faults.lane_change_drop: a dropped command never reaches SUMO, and the CAV keeps its lane.
  const bool change = d.target_lane != lane && !faults_.DropLaneChange();
  if (d.target_lane != lane) intents_[cav.id] = !cav.opposite;
  if (change && d.target_lane == formulation::kOncomingLane) {
    // SUMO drops the change unless duration * vmax fits in the road left.
    const double left = std::max(0.0, settings_.road.length - frame.S(cav.x));
    world_.ChangeToOpposite(cav.id, std::clamp(0.5 * left / ctl.limits.v_max, 0.1, ctl.period));
    pending_out_.insert(cav.id);
  } else if (change) {
    world_.ChangeToOwn(cav.id);
    events_.NoteReturnCommand(cav.id, d.fallback != control::FallbackKind::kNone);
  } else if (lane == formulation::kOncomingLane) {
    // Staying in the oncoming lane: an explicit request to stay until the next decision,
    // so that SUMO does not run its own opposite-overtaking evaluation on the CAV (in
    // SUMO 1.15 it can produce NaN and abort; docs/decisions/sim.md, "Holding the oncoming lane").
    world_.HoldOpposite(cav.id, ctl.period + settings_.run.step);
  }
  ramps_[cav.id] = SpeedRamp{cav.speed, d.target_speed, 0, period_steps_};
  world_.ShowCav(cav.id, d.fallback != control::FallbackKind::kNone ? CavShown::kFallback
                         : d.target_lane == formulation::kOncomingLane ? CavShown::kOncomingLane
                                                                       : CavShown::kOwnLane);
}

void ClosedLoop::Step(long k) {
  for (auto& [id, ramp] : ramps_) world_.SetSpeed(id, ramp.Next());
  for (const Insertion& in : demand_.Step()) world_.Insert(in);
  world_.Step();
  const double now = formulation::StepTime(k + 1, settings_.run.step);
  previous_ = std::move(scene_);
  scene_ = world_.ReadScene();
  Record(k, now);
  ReportProgress(k, now);
}

void ClosedLoop::Record(long k, double now) {
  for (const SumoCollision& c : world_.Collisions()) {
    Collision col;
    col.time = now;
    col.a = std::min(c.collider, c.victim);
    col.b = std::max(c.collider, c.victim);
    col.a_cav = world_.IsCav(col.a) || col.a.rfind("cav.", 0) == 0;
    col.b_cav = world_.IsCav(col.b) || col.b.rfind("cav.", 0) == 0;
    col.source = "sumo";
    col.type = c.type;
    collisions_.Add(col);
  }
  for (Collision& c : GeometricCollisions(now, previous_, scene_)) collisions_.Add(std::move(c));
  metrics_.OnTeleports(world_.StartingTeleports());
  for (const auto& [id, dir] : world_.Arrived()) metrics_.OnArrived(now, dir);
  std::set<std::string> on_road;
  for (const control::VehicleState& v : scene_) on_road.insert(v.id);
  for (auto it = ramps_.begin(); it != ramps_.end();) {
    if (on_road.count(it->first)) {
      ++it;
      continue;
    }
    controller_.Forget(it->first);
    perception_.Forget(it->first);
    it = ramps_.erase(it);
  }
  safety_.Update(now, previous_, scene_, metrics_.Measuring(now));
  events_.Update(now, scene_);
  WriteClosedAttempts();
  metrics_.OnStep(now, scene_);
  if (trajectory_every_ > 0 && (k + 1) % trajectory_every_ == 0) outputs_.Trajectories(now, scene_);
}

void ClosedLoop::ReportProgress(long k, double now) {
  if (!progress_ || settings_.run.progress_interval <= 0) return;
  const auto wall_now = std::chrono::steady_clock::now();
  const bool last = k + 1 == total_steps_;
  if (std::chrono::duration<double>(wall_now - last_progress_).count() < settings_.run.progress_interval && !last)
    return;
  last_progress_ = wall_now;
  const double wall = std::chrono::duration<double>(wall_now - wall_start_).count();
  std::cerr << "\rsimulate: t = " << std::fixed << std::setprecision(1) << now << " / " << settings_.run.duration
            << " s, real-time factor " << std::setprecision(2) << (wall > 0 ? now / wall : 0.0) << "x, vehicles "
            << scene_.size() << ", attempts " << events_.attempts().size() << ", collisions "
            << collisions_.all().size() << std::flush;
  if (last) std::cerr << "\n";
}

}  // namespace overtake::sim
