// Surrogate safety measures of a run, computed from the scenes of every SUMO step (FHWA SSAM
// conventions, reports FHWA-HRT-08-049/-051): time-to-collision (TTC) of CAV-involved pairs,
// conflicts (TTC <= 1.5 s, one per vehicle pair and episode), HDV hard brakes and the CAV lane
// change that preceded them, and standoffs (a CAV standing in the oncoming lane).
// docs/simulation.md (metrics) defines every key; docs/decisions/sim.md compares with SUMO's SSM.
#pragma once

#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "control/scene.h"

namespace overtake::sim {

struct SafetySettings {
  double step = 0.1;                // SUMO step, s (the deceleration of a step is its speed drop / step)
  double ttc_threshold = 1.5;       // s: a conflict is TTC <= this (SSAM)
  double episode_gap = 1.0;         // s above the threshold (or undefined) that ends an episode
  double hdv_comfort_decel = 4.5;   // m/s²: the HDVs' `decel` (sim/vehicle_types.cc)
  double brake_tolerance = 1e-6;    // m/s: speed-drop tolerance per step (floating point, not physics)
  double lane_change_window = 2.0;  // s: a CAV lane change at most this long before a hard brake
  double attribution_range = 50.0;  // m: a CAV ahead in the HDV's lane within this bumper gap
  double standoff_speed = 1.0;      // m/s: a CAV in the oncoming lane below this is standing
};

// Time-to-collision of one pair at one step. `a` is the vehicle whose view found the pair:
// the follower for own-lane pairs; for head-on pairs the ids are ordered (a < b).
enum class ConflictKind { kOwnLane, kHeadOn };
struct PairTtc {
  std::string a, b;
  ConflictKind kind = ConflictKind::kOwnLane;
  double gap = 0.0;  // bumper to bumper, m (< 0: bodies overlap)
  double ttc = std::numeric_limits<double>::infinity();  // s; +inf when not closing
};

// Every CAV-involved pair adjacent in one physical lane, with its TTC (finite or not):
//   own lane: a vehicle and the nearest same-direction vehicle ahead of it in its physical lane,
//     TTC = gap / (v_follower - v_leader) when v_follower > v_leader;
//   head-on:  a vehicle and the nearest opposite-direction vehicle ahead of it in its physical
//     lane (the two face each other), TTC = gap / (v_a + v_b) when v_a + v_b > 0.
// "Ahead" orders body centres along the vehicle's direction of travel; the gap runs from the
// vehicle's front to the near end of the other's body interval [min(x, RearX), max(x, RearX)].
// Overlapping bodies (gap <= 0) give TTC = 0 (a collision), as in SUMO's SSM device.
std::vector<PairTtc> AdjacentPairTtc(const control::Scene& scene);

struct ConflictEpisode {
  std::string a, b;  // as in PairTtc
  bool a_cav = false, b_cav = false;
  ConflictKind kind = ConflictKind::kOwnLane;
  double start = 0.0;       // first step with TTC <= threshold, s
  double last = 0.0;        // last step with TTC <= threshold, s
  double min_ttc = std::numeric_limits<double>::infinity();
  double min_ttc_time = 0.0;
  bool measured = false;    // started after the warm-up
  bool Involves(const std::string& id) const { return a == id || b == id; }
};

struct HardBrake {
  std::string hdv;
  double start = 0.0, last = 0.0;  // first and last step braking harder than comfortable, s
  double max_decel = 0.0;          // m/s²
  std::string cav;                 // the CAV whose lane change preceded it ("" when none)
  double cav_lane_change_time = 0.0;
  // Without such a CAV: the oncoming CAV that was the HDV's nearest vehicle ahead, facing it in
  // its lane, at a hard step (a CAV in the oncoming lane for longer than the window).
  std::string facing_cav;
  bool measured = false;
  bool cav_caused() const { return !cav.empty(); }
  bool cav_facing() const { return cav.empty() && !facing_cav.empty(); }
};

struct Standoff {
  std::string cav;
  double start = 0.0, last = 0.0;  // first and last step standing in the oncoming lane, s
  double duration = 0.0;           // s: steps standing x step
  bool measured = false;
};

// What one attempt saw, for events.csv (SafetyMonitor::ForAttempt).
struct AttemptSafety {
  double min_ttc = std::numeric_limits<double>::infinity();  // s, +inf when never finite
  int conflicts = 0;   // conflict episodes of the CAV whose span [first, last step <= threshold] meets the attempt
  int standoffs = 0;   // standoff episodes of the CAV overlapping the attempt
};

class SafetyMonitor {
 public:
  explicit SafetyMonitor(SafetySettings settings = {}) : s_(settings) {}

  // Once per SUMO step, after the step: the scenes before and after it, and whether `time` is
  // in the measured window (after the warm-up). Episodes are tracked over the whole run; the
  // totals of Json() count the episodes that started in the measured window.
  void Update(double time, const control::Scene& previous, const control::Scene& scene, bool measured);
  // Closes the episodes still open at the end of the run (before Json()).
  void Finish(double time);

  // Min TTC of `cav` over the steps in [start, end] (both included: `end` is the step of its
  // return, when a cut-in has its TTC) and the conflicts / standoffs it was part of in that
  // window. Call when the attempt closes (EventDetector::TakeClosed), in the same step or
  // within 5 s of its CAV leaving the road: older samples of departed CAVs are dropped.
  AttemptSafety ForAttempt(const std::string& cav, double start, double end) const;

  // Run totals for metrics.json: min_ttc_s (null when never finite in the measured window),
  // conflicts, conflicts_own_lane, conflicts_head_on, hdv_hard_brakes, hdv_hard_brakes_cav_caused,
  // hdv_hard_brakes_cav_facing, standoffs, standoff_s, standoff_max_s, ttc_threshold_s.
  nlohmann::json Json() const;
  // Every episode (conflicts, hard brakes, standoffs) of the whole run, with its `measured` flag.
  nlohmann::json EventsJson() const;

  std::optional<double> min_ttc() const;
  const std::vector<ConflictEpisode>& conflicts() const { return conflicts_; }
  const std::vector<HardBrake>& hard_brakes() const { return brakes_; }
  const std::vector<Standoff>& standoffs() const { return standoffs_; }

 private:
  using PairKey = std::pair<std::string, std::string>;  // unordered pair, first < second
  struct LaneChange {
    double time;
    std::string cav;
    int from, to;  // physical lanes
  };
  void UpdateConflicts(double time, const control::Scene& scene, const std::vector<PairTtc>& pairs, bool measured);
  void UpdateHardBrakes(double time, const control::Scene& previous, const control::Scene& scene, bool measured);
  void UpdateStandoffs(double time, const control::Scene& scene, bool measured);
  // The CAV that caused a hard brake of `hdv` at `time`, if any (with the time of its lane change).
  std::optional<std::pair<std::string, double>> Culprit(const control::VehicleState& hdv, double time,
                                                        const control::Scene& scene) const;

  SafetySettings s_;
  double min_ttc_ = std::numeric_limits<double>::infinity();  // measured window
  std::vector<ConflictEpisode> conflicts_;
  std::map<PairKey, size_t> open_conflicts_;  // -> index in conflicts_
  std::vector<HardBrake> brakes_;
  std::map<std::string, size_t> open_brakes_;
  std::vector<Standoff> standoffs_;
  std::map<std::string, size_t> open_standoffs_;
  std::vector<LaneChange> lane_changes_;  // of CAVs, the last lane_change_window seconds
  // Per CAV: (time, min TTC over its pairs) of the steps with a finite TTC.
  std::map<std::string, std::vector<std::pair<double, double>>> cav_ttc_;
  std::map<std::string, double> cav_last_seen_;
};

}  // namespace overtake::sim
