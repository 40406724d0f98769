// Numbers the paper reports, which the figures and report.md hold results against.
#pragma once

namespace overtake::experiments {

// Mean MI-MPC solve time per control step of the paper's controller (sd 13.19 ms), ms.
inline constexpr double kPaperMeanSolveMs = 32.36;
// The paper's gain of the cooperative over the single-agent approach, "around 40 %", in
// successful overtakes and in fewer unnecessary attempts (its penetration figures).
inline constexpr double kPaperCooperativeGain = 0.40;

}  // namespace overtake::experiments
