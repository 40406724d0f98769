// Predictions from shared plans (v2v.share_plans): a CAV whose plan was received is
// predicted by the plan, not by regression (prediction.h), and a plan that changes lanes
// puts the sender in both lanes of the receiver's instance.
//
// An instance vehicle keeps one lane over the horizon (FORMULATION.md), so a planned CAV is
// one instance vehicle per lane of the receiver's frame that the plan visits: in lane λ it is
// present at step j when the plan drives in λ at step j or at step j + 1 (the sender changes
// lanes right after step j, at the start of the period that ends at j + 1: counted in both
// lanes at step j), at its planned reference ŝ(j) = Frame::Reference and speed v̂(j) = its
// planned speed; at the other steps it stands inert, 3 W ahead (virtual_obstacles.h), where
// no reachable position meets it.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "control/scene.h"
#include "control/selection.h"
#include "control/shared_plans.h"
#include "formulation/instance.h"

namespace overtake::control {

using PlanMap = std::map<std::string, SharedPlan>;

// True when `plan` (shifted to the instance's time) has `horizon` steps of length `dt`, so
// that its steps are the instance's.
bool FitsInstance(const SharedPlan& plan, int horizon, double dt);

// Frame::Reference of the sender at step j: its front bumper in `frame`, plus its length when
// it travels against the frame's direction (its front then faces the frame's owner).
double PlannedReference(const SharedPlan& plan, const Frame& frame, int j);

// True when the sender is in `lane` (of `frame`) at step j (0 <= j <= H), by the rule above.
bool PresentIn(const SharedPlan& plan, const Frame& frame, int lane, int j);

// The instance vehicle of `plan` in `lane` of `frame`, or nothing when the plan never visits
// it. `instance` gives the ego position (for the inert steps) and the horizon.
std::optional<formulation::Vehicle> PlannedVehicle(const SharedPlan& plan, const Frame& frame, int lane,
                                                   const formulation::Instance& instance);

// Marks the selected vehicles whose plan fits and puts them, at step 0, in the lane they were
// selected in (Selected::planned); the others stay predicted by regression.
void MarkPlanned(std::vector<Selected>& selected, const PlanMap& plans, const Frame& frame, int horizon, double dt);

// True when `plan` has right of way over a CAV whose own claim is `own_claim` (kNoClaim:
// none): the earlier claim wins; at equal claims, the smaller sender id; a plan without a
// claim (its sender back in its own lane from step 1 on) has none.
bool HasRightOfWay(const SharedPlan& plan, double own_claim, const std::string& own_id);

}  // namespace overtake::control
