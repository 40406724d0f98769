// The MI-MPC instance of one CAV at one controller period, in the CAV's own frame.
#pragma once

#include <vector>

#include "formulation/instance.h"
#include "control/plan_prediction.h"
#include "control/scene.h"
#include "control/selection.h"
#include "control/settings.h"

namespace overtake::control {

inline constexpr const char* kRoadEndId = "road_end";
inline constexpr const char* kHaltedLeaderId = "halted_leader_block";
// SUMO's halting speed (a vehicle slower than this accumulates waiting time), m/s.
inline constexpr double kSumoHaltingSpeed = 0.1;

// True when SUMO would refuse a change of the ego into the oncoming lane: SUMO 1.15
// (MSLaneChanger::changeOpposite, "not changing to avoid deadlock") silently drops a
// TraCI change to the opposite lane while the own-lane leader has been halting (speed
// < 0.1 m/s) for >= 1 s, whatever the lane-change mode. With the predictions of the
// selected vehicles: the ego is in its own lane and its nearest own-lane leader travelling
// in its direction is predicted below kSumoHaltingSpeed at some step of the horizon.
bool OncomingLaneBlockedByHaltedLeader(const formulation::Instance& instance, const std::vector<Selected>& selected,
                                       int ego_dir);

// Ego: s0 = S(x), v0 = measured speed, l0 = Frame::Lane. Each selected vehicle p gets
// v̂p = PredictSpeeds(memory, v, v̄, H, H_a) and ŝp = PredictPositions(s0, ±1, v̂p, Ts)
// (+1 travelling with the ego, -1 oncoming). With road_end_wall, a standing obstacle fills
// the oncoming lane from the road end on (ŝ = L + 1000, length 1000): the CAV must be back
// in its lane, by the margin M0, before the road ends (beyond the paper).
// With halted_leader_block and OncomingLaneBlockedByHaltedLeader, a standing obstacle fills
// the oncoming lane from 50 m behind the ego to 1000 m past that leader: the actuator
// (SUMO) cannot leave the lane behind a halted leader, so the MPC must not plan it
// (docs/decisions/sim.md, "Refused lane changes").
// With `plans` (v2v.share_plans), a selected vehicle marked `planned` is predicted by its plan
// in its lane (PlannedVehicle), and when the plan also visits the other lane, a second vehicle
// for it there follows the selected ones (plan_prediction.h); the cautious-leader rule is for
// regressed leaders only.
formulation::Instance BuildInstance(const VehicleState& ego, const Frame& frame, const std::vector<Selected>& selected,
                                    const ControlSettings& control, int accel_horizon, const PlanMap* plans = nullptr);

}  // namespace overtake::control
