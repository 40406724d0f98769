// Virtual obstacles: vehicles no sensor sees, added to an instance to state a requirement in
// the problem's own terms. Each is a standing body of length W = kWallLength (longer than
// any position the ego can reach in a horizon) whose (C3)/(C4) row, |ŝw(j) - s(j)| >= W + m,
// rules out every reachable position at the steps it is placed at, and nothing at the other
// steps (there it stands 3 W away). The instance stays an ordinary overtake-miqp/1 instance,
// so every backend solves it exactly as it solves the paper's.
#pragma once

#include <algorithm>
#include <string>

#include "formulation/instance.h"

namespace overtake::control {

inline constexpr double kWallLength = 10000.0;

// Where a body stands at the steps it has no effect: 3 W ahead of the ego.
inline double InertPosition(const formulation::Instance& instance) { return instance.ego.s + 3 * kWallLength; }
// True when a body at `s` stands inert (more than 2 W from the ego: out of reach in a horizon).
inline bool IsInert(const formulation::Instance& instance, double s) {
  return s - instance.ego.s > 2 * kWallLength || instance.ego.s - s > 2 * kWallLength;
}
// The first step at which `vehicle` is not inert (H + 1 when it never is).
int FirstPresentStep(const formulation::Instance& instance, const formulation::Vehicle& vehicle);
// The last such step (-1 when it never is).
int LastPresentStep(const formulation::Instance& instance, const formulation::Vehicle& vehicle);

// Removes the virtual obstacles named `id` (appended after the selected rows, so the rows of
// real vehicles keep their indices).
void RemoveObstacles(formulation::Instance& instance, const std::string& id);

// D(j) = 0 for first <= j <= last: an oncoming-lane body centred on the ego's position.
void CloseOncomingLane(formulation::Instance& instance, int first, int last, const std::string& id);

// At `step`, in the own lane, s(step) >= front: an own-lane body whose forbidden interval
// (ŝw - W - M0, ŝw + W + M0) ends at `front`, i.e. ŝw = front - W - M0. With the row of a
// real own-lane vehicle whose reference is `front`, the ego can only be ahead of it at `step`
// when in its own lane.
void ForbidOwnLaneBehind(formulation::Instance& instance, int step, double front, const std::string& id);

// In the own lane, s(j) <= limit - M0 at every step 1..H: a standing own-lane body of length W
// whose rear is at `limit` (ŝw = limit + W; its row |ŝw - s| >= W + M0). A pass returns only
// behind what is not known to be free.
void CloseOwnLaneBeyond(formulation::Instance& instance, double limit, const std::string& id);

// u(1) <= u_max, in either lane: standing bodies at step 1 only, one per lane, whose rows bound
// s(1) = s0 + Ts (v0 + u(1)) / 2 exactly at u(1) = u_max. Own lane (v̂ = 0, mw = M0):
// ŝw = s0 + Ts (v0 + u_max)/2 + W + M0. Oncoming lane, where (C4) adds (Ml/v̄) u(1):
// ŝw = s0 + Ts v0/2 + u_max (Ts/2 + Ml/v̄) + W + M0, so that s(1) + (Ml/v̄) u(1) <= ŝw - W - M0
// reads u(1) (Ts/2 + Ml/v̄) <= u_max (Ts/2 + Ml/v̄).
void CapFirstSpeed(formulation::Instance& instance, double u_max, const std::string& id);

// Where unseen oncoming vehicles may be: beyond `sight` m ahead of the ego one coming at up to
// `speed`; with `fast_speed` > speed, also one at up to `fast_speed` beyond `fast_sight`.
struct UnseenReach {
  double sight = 0.0, speed = 0.0;
  double fast_sight = 0.0, fast_speed = 0.0;
  // The nearest an unseen vehicle's near end can be after t seconds, ahead of the ego's s0.
  double Near(double t) const {
    const double slow = sight - speed * t;
    return fast_speed > speed ? std::min(slow, fast_sight - fast_speed * t) : slow;
  }
};

// The unknown part of the oncoming lane, as the worst case the sensors allow (UnseenReach). A
// body of length W in the oncoming lane whose near end comes as near as `reach` allows, but
// (with `behind`, a known oncoming vehicle of the instance) never nearer than that vehicle's
// far end ŝb(j):
//   ŝ(j) = max(s0 + Near(Ts j), ŝb(j)) + W,  v̂(j) = max(speed, fast_speed)  (Frame::Reference
// of an oncoming body), so that (C4) keeps the ego, while in the oncoming lane, a margin short
// of the near end.
void AddUnseenOncoming(formulation::Instance& instance, const UnseenReach& reach, const std::string& id,
                       const formulation::Vehicle* behind = nullptr);
// The single-speed case: beyond `sight` anything may come at up to `speed`.
inline void AddUnseenOncoming(formulation::Instance& instance, double sight, double speed, const std::string& id) {
  AddUnseenOncoming(instance, UnseenReach{sight, speed, sight, speed}, id);
}

}  // namespace overtake::control
