// Vehicle insertion: Bernoulli arrivals at both road ends, and the scenario's placed vehicles.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "sim/settings.h"

namespace overtake::sim {

struct Insertion {
  std::string id;  // "cav.ab.12", "hdv.ba.3", ...
  bool cav = false;
  int dir = 0;
  double desired_speed = 0.0;  // HDV maximum speed, m/s (CAVs: unused)
  double pos = -1.0;           // departure position along its edge, m (-1: the road start)
  double speed = -1.0;         // departure speed, m/s (-1: SUMO's maximum safe speed)
};

// Each step and direction a vehicle arrives with probability p = flow / 60 * step
// (a Bernoulli process of rate flow veh/min); it is a CAV with probability `penetration`.
// HDV desired speeds from HdvDesiredSpeed with a standard normal draw. One RNG, seeded.
class Demand {
 public:
  Demand(const TrafficSettings& traffic, double step, std::uint64_t seed);
  std::vector<Insertion> Step();

 private:
  Insertion Make(bool cav, int dir);
  TrafficSettings traffic_;
  double p_;
  std::mt19937_64 rng_;
  int count_[2][2] = {{0, 0}, {0, 0}};  // [cav][dir]
};

// "type:dir:pos:speed" (type cav|hdv, dir ab|ba) -> Insertion placed at t = 0 with ids
// "cav.ab.s0", ...; throws config::ConfigError naming traffic.scenario on a bad entry.
std::vector<Insertion> ParseScenario(const std::vector<std::string>& entries);

}  // namespace overtake::sim
