// Settings of the CAV controller stack, as plain structs with in-class defaults (the
// paper's values where the paper gives one). Reading them from a config is the business of
// sim/settings.cc: this floor includes neither config/ nor libsumo.
#pragma once

#include <string>

#include "control/safe_distance.h"
#include "control/selection.h"
#include "formulation/instance.h"

namespace overtake::control {

// How CAVs drive. The MI-MPC modes differ in what each CAV knows (perception.h): its own
// sensors, plus V2V, or everything. The baselines have no MI-MPC: CAVs are plain SUMO
// vehicles (CAV limits, Krauss with sigma 0) that overtake with LC2013's opposite-lane
// logic on perfect information (kSumoLc2013) or never leave their lane (kNoOvertake).
enum class Mode { kSingle, kCooperative, kGlobal, kSumoLc2013, kNoOvertake };

// True for the modes in which the MI-MPC controller drives the CAVs.
inline bool IsMpcMode(Mode mode) { return mode == Mode::kSingle || mode == Mode::kCooperative || mode == Mode::kGlobal; }

struct CavSettings {
  Mode mode = Mode::kCooperative;    // single | cooperative | global | sumo-lc2013 | no-overtake
  double sensor_range = 150.0;       // L_s, m (paper: 150)
  double half_width = 0.9;           // L_c, half a vehicle width, m
  int max_observed = 5;              // at most this many vehicles sensed (paper: five)
  bool sense_adjacent_follower = true;  // also sense the nearest vehicle behind in the other lane
  double comm_range = 300.0;         // V2V range, m (the paper gives none)
  double v2v_delay = 0.0;            // message age, s (rounded to controller periods)
  double v2v_loss = 0.0;             // probability that a message is lost, 0..1
  int memory = 4;                    // velocity memory: samples (one per Ts) for the slope
  int accel_horizon = 4;             // H_a: steps the slope is projected, then held (not in the paper; the safe profile's default is 1, sim/settings.cc)
  double length = 5.0;               // CAV length, m
  double track_timeout = 2.0;        // an occluded track is kept (dead reckoning) this long, s
  double unseen_speed = 20.0;        // speed assumed for a vehicle nobody sees (safe profile: sight distance), m/s
  // Cooperative perception (beyond the paper; coverage.h, candidate_problems.h):
  bool rear_covers = true;           // a CAV's cover also runs back to its sensed follower (and the other lane behind)
  bool known_return_gap = false;     // a pass returns into its own lane only within the stretch known ahead (off: measured)
  bool own_lane_memory = true;       // with known_return_gap: the own lane's covers are remembered too
  int relay_hops = 1;                // a CAV forwards the messages it received last period, up to this many hops (0: none)
  double cover_memory = 20.0;        // covers (own and received) are remembered this long, aged at their far end, s
  // Top speed of an unseen HDV, m/s: an unseen vehicle within the stretch that V2V keeps free of
  // unknown CAVs is an HDV (sim/settings.cc defaults it to the HDVs' top desired speed; >= unseen_speed: off).
  double unseen_hdv_speed = 20.0;
  // The speed an unseen HDV is assumed at: never more than any unseen vehicle's.
  double UnseenHdvSpeed() const { return unseen_hdv_speed < unseen_speed ? unseen_hdv_speed : unseen_speed; }
  // The unseen oncoming vehicle stays behind the farthest known oncoming vehicle before the end of
  // the sight: in a lane no vehicle gets ahead of the one in front of it while HDVs do not overtake
  // (sim/settings.cc turns it off under traffic.hdv_opposite_overtaking = true).
  bool unseen_behind_known = true;
  // Plan sharing (v2v.*, beyond the paper; shared_plans.h): in cooperative and global mode
  // each CAV also broadcasts its plan, over the same links as its tracks (comm_range,
  // v2v_delay, v2v_loss); a received plan replaces the regression prediction of its sender
  // while it is at most plan_max_age old. Single mode has no V2V: no plans.
  bool share_plans = false;
  double plan_max_age = 1.0;         // s (two periods at Ts = 0.5)

  // True when plans are shared in this mode.
  bool SharesPlans() const { return share_plans && (mode == Mode::kCooperative || mode == Mode::kGlobal); }

  // Names the first bad field ("cav.<field>: ...") in `why`.
  bool IsValid(std::string* why) const;
};

// The controller: the paper's (one MI-MPC solve, relaxed and braking fallbacks), or the safe
// profile (stay and pass problems with commitment, and the safety shield; docs/decisions/sim.md).
enum class Profile { kSafe, kPaper };

// When the safe profile starts and continues a pass (candidate_problems.h): only on a plan that
// completes it against the worst case (kComplete), or while the first step of a plan aimed at a
// completion leaves a safe exit against the worst case (kContingency).
enum class PassRule { kComplete, kContingency };

struct ControlSettings {
  Profile profile = Profile::kSafe;  // safe | paper
  int horizon = 20;                  // H (paper: 10 s at 0.5 s)
  double period = 0.5;               // Ts, s (paper: 500 ms)
  formulation::Limits limits;        // v̄ 20, A_max 4, A_min -9 (paper)
  formulation::Weights weights;      // γ1 1, γ2 2, γ3 0.5
  formulation::Margins margins;      // 10, 5, 5, 10 (paper)
  // Per-solve wall-time limit, ms (inside the 500 ms budget). The backend's own
  // solver.<backend>.time_limit_ms also applies: the smaller of the two wins.
  double time_limit_ms = 400.0;
  bool fallback_previous_plan = true;  // fallback stage 0: the previous plan shifted, when still feasible
  double fallback_margin_scale = 0.5;  // fallback stage 1: re-solve with margins times this (0: skip)
  double fallback_decel = 4.0;       // fallback braking rate, m/s² (> 0)
  double fallback_return_gap = 2.0;  // fallback returns to the own lane with this gap free, m
  bool cautious_leaders = true;      // own-lane leaders are not predicted to accelerate
  bool queue_prediction = false;     // no vehicle predicted through the one ahead of it in its lane (queue_prediction.h)
  bool halted_leader_block = true;   // no oncoming lane behind a halted own-lane leader (SUMO refuses the change)
  bool road_end_wall = true;         // the oncoming lane ends at the road end (a virtual obstacle)
  bool warm_start = true;            // previous plan shifted one step as warm start
  // Safe profile only:
  double stay_decel = 4.5;           // the stay-and-brake plan the own lane always holds, m/s²
  double pass_gain = 1.0;            // a pass is started only when its optimum beats staying by this much
  double head_on_time = 1.0;         // extra time-to-collision kept to oncoming vehicles in the oncoming lane, s
  double pass_oncoming_accel = 0.5;  // a pass starts with oncoming vehicles closing in this much faster, m/s²
  bool pull_out_cap = true;          // the pass plan keeps the shield's pull-out stopping distance at u(1)
  // In the oncoming lane, when the committed plan would return behind the leader the pass
  // started behind (an abort), a completion ahead of it with the own-lane margins scaled by
  // this is taken instead when feasible (the shield still vets the cut-in); 1: off.
  double complete_margin_scale = 1.0;
  PassRule pass_rule = PassRule::kComplete;  // complete | contingency
  // In the oncoming lane, first try the committed problem with the return due by the step the
  // pass was planned to end at when it started (entry + H periods, at least step 1); the usual
  // committed problem (back by H) only when that has no plan: an abort that takes the nearest
  // gap instead of waiting beside a queue while the horizon recedes.
  bool return_deadline = false;
  // kContingency: the nominal problem's unseen vehicle beyond the sight comes at
  // cav.unseen_hdv_speed (true), or there is none: only the known traffic (false).
  bool contingency_unseen_hdv = true;
  // kContingency: the nominal plan need not be back in the own lane (nor ahead of the leader) by
  // H: a pass of a platoon longer than the horizon goes on while its first step leaves an exit.
  bool contingency_open_end = false;
  // Sight-seeking: behind a slower leader, while the pass is infeasible with the sight the CAV
  // has but feasible with the whole road seen, u(1) <= v_leader + seek_sight_gain (z - z*), so
  // that the front-to-front gap z tends to z*, where the CAV's own sensor sees the other lane to
  // its range (Situation::full_view_gap).
  bool seek_sight = false;
  double seek_sight_gain = 0.2;      // 1/s
  double emergency_head_on_s = 2.0;  // shield: head-on time below which a return takes any free gap, s
  SafetyModel safety;                // shield: braking of the CAV and of others, human followers
  // Vehicles handed to the MI-MPC per lane (paper: 3 + 1 own lane, 2 + 1 oncoming). The safe
  // profile's default takes 4 oncoming leaders: a pass of 4-5 s meets the oncoming vehicles of
  // up to ~150 m (sim/settings.cc sets the default by profile).
  SelectionLimits selection;

  // Names the first bad field ("control.<field>: ...") in `why`.
  bool IsValid(std::string* why) const;
};

}  // namespace overtake::control
