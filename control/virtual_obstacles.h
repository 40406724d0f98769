// Virtual obstacles: vehicles no sensor sees, added to an instance to state a requirement in
// the problem's own terms. Each is a standing body of length W = kWallLength (longer than
// any position the ego can reach in a horizon) whose (C3)/(C4) row, |ŝw(j) - s(j)| >= W + m,
// rules out every reachable position at the steps it is placed at, and nothing at the other
// steps (there it stands 3 W away). The instance stays an ordinary overtake-miqp/1 instance,
// so every backend solves it exactly as it solves the paper's.
#pragma once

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

// D(j) = 0 for first <= j <= last: an oncoming-lane body centred on the ego's position.
void CloseOncomingLane(formulation::Instance& instance, int first, int last, const std::string& id);

// At `step`, in the own lane, s(step) >= front: an own-lane body whose forbidden interval
// (ŝw - W - M0, ŝw + W + M0) ends at `front`, i.e. ŝw = front - W - M0. With the row of a
// real own-lane vehicle whose reference is `front`, the ego can only be ahead of it at `step`
// when in its own lane.
void ForbidOwnLaneBehind(formulation::Instance& instance, int step, double front, const std::string& id);

// The unknown part of the oncoming lane, as the worst case the sensors allow: beyond the
// sight distance anything may come, at up to `speed`. A body of length W in the oncoming lane
// whose near end starts at s0 + sight and approaches at `speed`:
//   ŝ(j) = s0 + sight + W - speed Ts j,  v̂(j) = speed  (Frame::Reference of an oncoming body),
// so that (C4) keeps the ego, while in the oncoming lane, a margin short of the near end.
void AddUnseenOncoming(formulation::Instance& instance, double sight, double speed, const std::string& id);

}  // namespace overtake::control
