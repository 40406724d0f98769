// SUMO's own surrogate safety measures as a cross-check of sim/safety_measures.h:
//  - its SSM device (MSDevice_SSM) on the CAVs: the options that enable it, and a reader of its
//    XML output (one <conflict> per encounter, with <minTTC>);
//  - its "emergency braking" warnings (a vehicle braking harder than its vType decel) in the
//    error log, the cross-check of the HDV hard brakes.
// Observed with SUMO 1.15 (docs/decisions/sim.md, "SSAM and SUMO's SSM device").
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace overtake::sim {

// File name of the SSM output in the run folder.
inline constexpr const char* kSsmFileName = "sumo-ssm.xml";
// vType (or vehicle) parameter that equips a vehicle with the device. SUMO 1.15 builds devices
// when a vehicle is created: Vehicle::setParameter(id, "has.ssm.device", "true") after
// Vehicle::add throws "Creating device of type 'ssm' is not supported", so the parameter goes
// on the CAV vType once after load (VehicleType::setParameter), before any CAV is inserted.
inline constexpr const char* kSsmDeviceParam = "has.ssm.device";

// The SUMO options of the device: measures "TTC DRAC PET", thresholds (TTC s, DRAC m/s², PET s),
// output file, detection range (SUMO's default 50 m misses TTC <= 1.5 s at closing speeds above
// 33 m/s, e.g. head-on 20 + 20 m/s at 60 m). No --device.ssm.probability: it equips everyone.
std::vector<std::string> SsmSumoArguments(const std::filesystem::path& file, double ttc_threshold = 1.5,
                                          double drac_threshold = 3.0, double pet_threshold = 2.0,
                                          double range = 100.0);

// SUMO warns "performs emergency braking" when a step's deceleration d has a severity
// (d - decel) / (emergencyDecel - decel) of at least --emergencydecel.warning-threshold
// (default 1: only at the full emergencyDecel, 9 m/s² for the HDVs). Measured with 1.15: an HDV
// braking at 5.74, 6.48, 7.40, 8.61, 9.00 m/s² was reported with severities 0.27-1.00 at a
// threshold of 1e-4, only at 7.40 and above at 0.5, only at 9.00 at 1. A threshold of 1e-4 makes
// SUMO's warnings for the HDVs (decel 4.5, emergencyDecel 9) mean d > 4.5005 m/s², our hard brake.
// The CAVs (decel = emergencyDecel = 9) are reported only above 9 m/s² at any threshold.
std::vector<std::string> EmergencyWarningArguments(double severity = 1e-4);

// Both cross-checks, for `sim.sumo_ssm`: the SSM device writing `run_dir`/sumo-ssm.xml and the
// emergency-braking warning threshold (the warnings go to SUMO's error log).
std::vector<std::string> SumoCrossCheckArguments(const std::filesystem::path& run_dir);

// One <conflict> of the SSM output: an encounter of ego (equipped) with foe; SUMO writes one
// when any measure passed its threshold, so min_ttc may be above the TTC threshold or "NA".
struct SsmEncounter {
  double begin = 0, end = 0;
  std::string ego, foe;
  std::optional<double> min_ttc;  // s
  double min_ttc_time = 0;        // s (SUMO labels a step's values with the step's start time)
  int min_ttc_type = -1;          // SUMO encounter type at the min: 1-3, 18 following, 20 oncoming
};

// Parses the SSM XML text; throws std::runtime_error on a malformed <conflict> element.
std::vector<SsmEncounter> ParseSsmXml(const std::string& text);
// nullopt when the file does not exist (SUMO writes it only when the device ran).
std::optional<std::vector<SsmEncounter>> ReadSsmFile(const std::filesystem::path& path);

struct SsmSummary {
  int records = 0;    // <conflict> elements with a min TTC in the measured window
  int conflicts = 0;  // encounters with min TTC <= threshold, per unordered vehicle pair: records of
                      // the same pair overlapping in time (ego/foe both equipped) count once
  int conflicts_own_lane = 0;  // following types (1, 2, 3, 18)
  int conflicts_head_on = 0;   // oncoming (20)
  std::optional<double> min_ttc;  // over the records; exact when <= threshold (SUMO does not log
                                  // an encounter whose measures all stayed above the thresholds)
};
SsmSummary SummarizeSsm(const std::vector<SsmEncounter>& encounters, double ttc_threshold, double measured_from);

// metrics.json: sumo_ssm_conflicts, sumo_ssm_conflicts_own_lane, sumo_ssm_conflicts_head_on,
// sumo_ssm_records, sumo_ssm_min_ttc_s (null when none).
nlohmann::json SsmJson(const SsmSummary& summary);

// One line "Warning: Vehicle 'ID' performs emergency braking on lane 'L' with decel=D, wished=W,
// severity=S, time=T." of SUMO's error log (written by 1.15 even with --no-warnings true; T is
// the start of the step whose deceleration it reports, one step before the scene that shows it).
struct SumoEmergencyBrake {
  std::string vehicle;
  double time = 0, decel = 0, wished = 0;
};
std::vector<SumoEmergencyBrake> ParseEmergencyBraking(const std::string& log_text);

// Emergency-braking episodes of the vehicles for which `counts` is true, from `measured_from`
// on: warnings of one vehicle less than `episode_gap` s apart are one episode.
int CountEmergencyBrakeEpisodes(const std::vector<SumoEmergencyBrake>& warnings,
                                const std::function<bool(const std::string&)>& counts, double measured_from,
                                double episode_gap = 1.0);

}  // namespace overtake::sim
