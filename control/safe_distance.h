// Safe distances in one lane, in the spirit of Responsibility-Sensitive Safety (RSS:
// Shalev-Shwartz, Shammah, Shashua 2017) and of the Krauss car-following model that SUMO's
// human drivers use. Gaps are bumper to bumper, speeds m/s, decelerations m/s² (> 0).
#pragma once

namespace overtake::control {

struct SafetyModel {
  double ego_brake = 9.0;       // b_e: the CAV's emergency braking (= -A_min), m/s²
  double leader_brake = 9.0;    // b_max: the hardest any vehicle ahead may brake, m/s²
  double min_gap = 2.5;         // g_min: gap kept at standstill, m (SUMO's minGap)
  double follower_tau = 1.0;    // τ: a human follower's headway (Krauss tau), s
  double follower_decel = 4.5;  // b_f: a human follower's comfortable deceleration (Krauss decel), m/s²
  double sim_step = 0.1;        // Δt: the step at which a Krauss follower updates its speed, s
};

// Largest speed u1 to command for the end of a period of length Ts such that the ego,
// ramping v0 -> u1 over the period (the MPC's trapezoid) and then braking at b_e, stops
// g_min behind where a leader at v_l, braking at b_max from now, stops:
//   gap + v_l²/(2 b_max) - Ts (v0 + u1)/2 - u1²/(2 b_e) >= g_min,
// i.e. u1 <= b_e (-Ts/2 + sqrt(Ts²/4 + 2 C / b_e)), C = gap + v_l²/(2 b_max) - Ts v0/2 - g_min;
// 0 when C < 0 (no speed keeps the invariant: brake as hard as possible).
double MaxSafeSpeed(double gap, double v0, double v_leader, double period, const SafetyModel& model);

// Gap a Krauss follower at v_f needs behind a leader at v_l (which it credits with braking
// b_e) so that it need not brake harder than b_f. Krauss's safe speed
//   v_safe = -τ b_f + sqrt((τ b_f)² + v_l² b_f / b_e + 2 b_f g)
// must stay >= v_f - b_f Δt:
//   g >= [(v_f - b_f Δt + τ b_f)² - (τ b_f)² - v_l² b_f / b_e] / (2 b_f),
// plus the standstill gap g_min that SUMO's gap excludes.
double FollowerComfortGap(double v_follower, double v_leader, const SafetyModel& model);

}  // namespace overtake::control
