// Collisions: SUMO's reports and the project's own geometric check, de-duplicated per pair.
#pragma once

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "control/scene.h"

namespace overtake::sim {

struct Collision {
  double time = 0.0;
  std::string a, b;         // vehicle ids, a < b
  bool a_cav = false, b_cav = false;
  std::string source;       // "sumo" or "geometric"
  std::string type;         // SUMO's type (e.g. "frontal") or "overlap" / "crossed"
  bool involves_cav() const { return a_cav || b_cav; }
  // "cav-cav", "cav-hdv" or "hdv-hdv"
  std::string Involved() const;
};

// Geometric check on the global axis, per physical lane, every step:
//   overlap:  bodies [min(rear, front), max(rear, front)] of two vehicles in one lane intersect;
//   crossed:  two vehicles in the same lane at this and the previous step whose centers
//             changed order (they passed through each other between steps).
std::vector<Collision> GeometricCollisions(double time, const control::Scene& previous, const control::Scene& current);

// Keeps the first report of each unordered pair (SUMO repeats a collision every step
// with collision.action=warn, and both checks may see the same one).
class CollisionLog {
 public:
  // Returns true when the pair is new.
  bool Add(Collision c);
  const std::vector<Collision>& all() const { return all_; }

 private:
  std::set<std::pair<std::string, std::string>> seen_;
  std::vector<Collision> all_;
};

}  // namespace overtake::sim
