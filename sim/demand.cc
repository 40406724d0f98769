#include "sim/demand.h"

#include <sstream>

#include "config/config.h"
#include "control/scene.h"
#include "sim/vehicle_types.h"

namespace overtake::sim {

Demand::Demand(const TrafficSettings& traffic, double step, std::uint64_t seed)
    : traffic_(traffic), p_(traffic.flow / 60.0 * step), rng_(seed) {}

Insertion Demand::Make(bool cav, int dir) {
  Insertion in;
  in.cav = cav;
  in.dir = dir;
  in.id = std::string(cav ? "cav" : "hdv") + (dir == control::kForward ? ".ab." : ".ba.") + std::to_string(count_[cav][dir]++);
  std::normal_distribution<double> g(0.0, 1.0);
  const double draw = g(rng_);
  in.desired_speed = HdvDesiredSpeed(traffic_, draw);
  return in;
}

std::vector<Insertion> Demand::Step() {
  std::vector<Insertion> out;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int dir : {control::kForward, control::kBackward}) {
    const double arrival = u(rng_);
    const double type = u(rng_);
    if (arrival < p_) out.push_back(Make(type < traffic_.penetration, dir));
  }
  return out;
}

std::vector<Insertion> ParseScenario(const std::vector<std::string>& entries) {
  std::vector<Insertion> out;
  int n = 0;
  for (const std::string& e : entries) {
    std::vector<std::string> f;
    std::stringstream ss(e);
    for (std::string part; std::getline(ss, part, ':');) f.push_back(part);
    auto bad = [&](const std::string& why) {
      return config::ConfigError("traffic.scenario: \"" + e + "\": " + why + " (expected type:dir:pos:speed)");
    };
    if (f.size() != 4) throw bad("four fields");
    Insertion in;
    if (f[0] != "cav" && f[0] != "hdv") throw bad("type must be cav or hdv");
    if (f[1] != "ab" && f[1] != "ba") throw bad("dir must be ab or ba");
    in.cav = f[0] == "cav";
    in.dir = f[1] == "ab" ? control::kForward : control::kBackward;
    try {
      in.pos = std::stod(f[2]);
      in.speed = std::stod(f[3]);
    } catch (const std::exception&) {
      throw bad("pos and speed must be numbers");
    }
    if (in.pos < 0 || in.speed < 0) throw bad("pos and speed must be >= 0");
    in.desired_speed = in.speed;
    in.id = f[0] + "." + f[1] + ".s" + std::to_string(n++);
    out.push_back(in);
  }
  return out;
}

}  // namespace overtake::sim
