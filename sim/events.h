// Overtaking attempts, detected from the CAVs' lanes step by step.
#pragma once

#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "control/scene.h"

namespace overtake::sim {

// An attempt starts when a CAV enters the oncoming lane and ends when it returns. It
// succeeds when, on return, the CAV is ahead of at least one same-direction vehicle that
// was ahead of it in its own lane when it left. A CAV that leaves the road (or the run ends)
// while in the oncoming lane ends its attempt as a failure ("left" / "unfinished").
struct Attempt {
  std::string cav;
  int dir = control::kForward;
  double start = 0.0, end = 0.0;  // s
  double start_s = 0.0, end_s = 0.0;  // CAV position in its frame, m
  std::set<std::string> ahead_at_start;  // same-direction own-lane vehicles ahead at start
  int passed = 0;                        // of those, behind the CAV at return
  bool success = false;
  std::string outcome = "open";          // success | failed | left | unfinished | open
  double min_gap_oncoming = std::numeric_limits<double>::infinity();  // front-to-front, m
  // Who brought the CAV back to its own lane (success / failed): "plan" (the MPC's plan),
  // "fallback" (a fallback's decision; EventDetector::NoteReturnCommand) or "sumo" (no return
  // command noted: SUMO moved it, e.g. LC2013 in the baselines). "" while open and for
  // attempts that did not return (left / unfinished).
  std::string ended_by;
};

class EventDetector {
 public:
  explicit EventDetector(double road_length) : road_length_(road_length) {}
  // Call once per simulation step with the CAVs' and everyone's states.
  void Update(double time, const control::Scene& scene);
  // Closes attempts still open at the end of the run.
  void Finish(double time);
  const std::vector<Attempt>& attempts() const { return done_; }
  // Attempts closed since the last call (for streaming to events.csv).
  std::vector<Attempt> TakeClosed();
  // The loop commanded `cav` back to its own lane, by the plan or by a fallback. Remembered on
  // the CAV's open attempt (the latest command wins) and set as Attempt::ended_by when it
  // returns; ignored when `cav` has no open attempt.
  void NoteReturnCommand(const std::string& cav, bool by_fallback);

 private:
  void Close(Attempt a, double time, const std::string& outcome);
  double road_length_;
  std::map<std::string, Attempt> open_;
  std::vector<Attempt> done_;
  size_t taken_ = 0;
};

// Bumper gap from `ego` to the nearest opposite-direction vehicle ahead of it in its
// physical lane (front to front, the two fronts face each other); +inf when none.
double GapToOncoming(const control::VehicleState& ego, const control::Scene& scene, double road_length);

}  // namespace overtake::sim
