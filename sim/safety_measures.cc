#include "sim/safety_measures.h"

#include <algorithm>
#include <cmath>

#include "formulation/time_grid.h"

namespace overtake::sim {
namespace {

using control::PhysicalLane;
using control::RearX;
using control::Scene;
using control::VehicleState;

constexpr double kEps = formulation::kTimeTolerance;  // time comparisons, s (formulation/time_grid.h)
constexpr double kKeepDeparted = 5.0;   // s a departed CAV's TTC samples are kept for ForAttempt

double Lo(const VehicleState& v) { return std::min(v.x, RearX(v)); }
double Hi(const VehicleState& v) { return std::max(v.x, RearX(v)); }
double Centre(const VehicleState& v) { return 0.5 * (v.x + RearX(v)); }

// Bumper gap from `v`'s front to the near end of `p`, which is ahead of `v` in `v`'s direction.
double GapAhead(const VehicleState& v, const VehicleState& p) {
  return v.dir == control::kForward ? Lo(p) - Hi(v) : Lo(v) - Hi(p);
}

double Ttc(double gap, double closing) {
  if (gap <= 0) return 0.0;  // bodies overlap: a collision
  return closing > 0 ? gap / closing : std::numeric_limits<double>::infinity();
}

std::pair<std::string, std::string> Key(const std::string& a, const std::string& b) {
  return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
}

std::map<std::string, const VehicleState*> ById(const Scene& scene) {
  std::map<std::string, const VehicleState*> m;
  for (const VehicleState& v : scene) m[v.id] = &v;
  return m;
}

// Indices of `scene` in physical lane `lane`, sorted by body centre on the global axis.
std::vector<size_t> LaneOrder(const Scene& scene, int lane) {
  std::vector<size_t> idx;
  for (size_t i = 0; i < scene.size(); ++i)
    if (PhysicalLane(scene[i]) == lane) idx.push_back(i);
  std::sort(idx.begin(), idx.end(), [&](size_t i, size_t j) {
    const double ci = Centre(scene[i]), cj = Centre(scene[j]);
    return ci != cj ? ci < cj : scene[i].id < scene[j].id;
  });
  return idx;
}

// The nearest vehicle ahead of `v` in its physical lane in its direction of travel (any
// direction of the other vehicle), or nullptr.
const VehicleState* NearestAhead(const VehicleState& v, const Scene& scene) {
  const double sign = control::DirSign(v.dir);
  const VehicleState* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (const VehicleState& p : scene) {
    if (p.id == v.id || PhysicalLane(p) != PhysicalLane(v)) continue;
    const double d = sign * (Centre(p) - Centre(v));
    if (d > 0 && d < best_d) {
      best_d = d;
      best = &p;
    }
  }
  return best;
}

// Drops the open episodes (index into `all`) whose last qualifying step is so long ago that the
// episode had ended by the previous step (`time - step`), e.g. when updates skipped steps.
template <typename Key, typename Episode>
void DropExpired(std::map<Key, size_t>& open, const std::vector<Episode>& all, double time, double step,
                 double gap) {
  for (auto it = open.begin(); it != open.end();)
    it = time - step - all[it->second].last >= gap - kEps ? open.erase(it) : std::next(it);
}

// The open episode of `key`, or a new one started at `time` (named by `init`).
template <class Key, class Episode, class Init>
Episode& OpenEpisode(std::map<Key, size_t>& open, std::vector<Episode>& all, const Key& key, double time,
                     bool measured, Init init) {
  auto it = open.find(key);
  if (it == open.end()) {
    Episode e;
    init(e);
    e.start = time;
    e.measured = measured;
    it = open.emplace(key, all.size()).first;
    all.push_back(std::move(e));
  }
  return all[it->second];
}

const char* KindName(ConflictKind k) { return k == ConflictKind::kOwnLane ? "own_lane" : "head_on"; }

}  // namespace

std::vector<PairTtc> AdjacentPairTtc(const Scene& scene) {
  std::vector<PairTtc> out;
  std::set<std::pair<std::string, std::string>> head_on_seen;
  for (int lane = 0; lane < 2; ++lane) {
    const std::vector<size_t> idx = LaneOrder(scene, lane);
    const size_t n = idx.size();
    constexpr size_t kNone = static_cast<size_t>(-1);
    // next[d][k] / prev[d][k]: the nearest position after / before k (in centre order) of a
    // vehicle travelling in direction d.
    std::vector<size_t> next[2] = {std::vector<size_t>(n, kNone), std::vector<size_t>(n, kNone)};
    std::vector<size_t> prev[2] = {std::vector<size_t>(n, kNone), std::vector<size_t>(n, kNone)};
    for (int d = 0; d < 2; ++d) {
      size_t seen = kNone;
      for (size_t k = n; k-- > 0;) {
        next[d][k] = seen;
        if (scene[idx[k]].dir == d) seen = k;
      }
      seen = kNone;
      for (size_t k = 0; k < n; ++k) {
        prev[d][k] = seen;
        if (scene[idx[k]].dir == d) seen = k;
      }
    }
    for (size_t k = 0; k < n; ++k) {
      const VehicleState& v = scene[idx[k]];
      const int own = v.dir, other = 1 - v.dir;
      const bool fwd = v.dir == control::kForward;
      const size_t leader = fwd ? next[own][k] : prev[own][k];
      const size_t oncoming = fwd ? next[other][k] : prev[other][k];
      if (leader != kNone) {
        const VehicleState& p = scene[idx[leader]];
        if (v.cav || p.cav) {
          const double gap = GapAhead(v, p);
          out.push_back({v.id, p.id, ConflictKind::kOwnLane, gap, Ttc(gap, v.speed - p.speed)});
        }
      }
      if (oncoming != kNone) {
        const VehicleState& p = scene[idx[oncoming]];
        if ((v.cav || p.cav) && head_on_seen.insert(Key(v.id, p.id)).second) {
          const double gap = GapAhead(v, p);
          const auto [a, b] = Key(v.id, p.id);
          out.push_back({a, b, ConflictKind::kHeadOn, gap, Ttc(gap, v.speed + p.speed)});
        }
      }
    }
  }
  return out;
}

void SafetyMonitor::Update(double time, const Scene& previous, const Scene& scene, bool measured) {
  const std::vector<PairTtc> pairs = AdjacentPairTtc(scene);
  UpdateConflicts(time, scene, pairs, measured);
  UpdateHardBrakes(time, previous, scene, measured);
  UpdateStandoffs(time, scene, measured);
}

void SafetyMonitor::UpdateConflicts(double time, const Scene& scene, const std::vector<PairTtc>& pairs,
                                    bool measured) {
  const auto by_id = ById(scene);
  DropExpired(open_conflicts_, conflicts_, time, s_.step, s_.episode_gap);
  std::map<std::string, double> cav_min;
  for (const PairTtc& p : pairs) {
    if (!std::isfinite(p.ttc)) continue;
    if (measured) min_ttc_ = std::min(min_ttc_, p.ttc);
    for (const std::string* id : {&p.a, &p.b}) {
      if (!by_id.at(*id)->cav) continue;
      auto [it, fresh] = cav_min.emplace(*id, p.ttc);
      if (!fresh) it->second = std::min(it->second, p.ttc);
    }
    if (p.ttc > s_.ttc_threshold) continue;
    const PairKey key = Key(p.a, p.b);
    ConflictEpisode& e = OpenEpisode(open_conflicts_, conflicts_, key, time, measured, [&](ConflictEpisode& c) {
      c.a = p.a;
      c.b = p.b;
      c.a_cav = by_id.at(p.a)->cav;
      c.b_cav = by_id.at(p.b)->cav;
      c.kind = p.kind;
    });
    e.last = time;
    if (p.ttc < e.min_ttc) {
      e.min_ttc = p.ttc;
      e.min_ttc_time = time;
    }
  }
  for (auto it = open_conflicts_.begin(); it != open_conflicts_.end();) {
    const ConflictEpisode& e = conflicts_[it->second];
    const bool left = !by_id.count(e.a) || !by_id.count(e.b);
    if (left || time - e.last >= s_.episode_gap - kEps)
      it = open_conflicts_.erase(it);
    else
      ++it;
  }
  for (const auto& [id, ttc] : cav_min) cav_ttc_[id].emplace_back(time, ttc);
  for (const VehicleState& v : scene)
    if (v.cav) cav_last_seen_[v.id] = time;
  for (auto it = cav_last_seen_.begin(); it != cav_last_seen_.end();) {
    if (time - it->second > kKeepDeparted) {
      cav_ttc_.erase(it->first);
      it = cav_last_seen_.erase(it);
    } else {
      ++it;
    }
  }
}

std::optional<std::pair<std::string, double>> SafetyMonitor::Culprit(const VehicleState& hdv, double time,
                                                                     const Scene& scene) const {
  const int lane = PhysicalLane(hdv);
  const VehicleState* nearest = NearestAhead(hdv, scene);
  const auto by_id = ById(scene);
  std::optional<std::pair<std::string, double>> best;
  for (const LaneChange& lc : lane_changes_) {
    if (time - lc.time > s_.lane_change_window + kEps || lc.time > time + kEps) continue;
    if (lc.from != lane && lc.to != lane) continue;
    auto c = by_id.find(lc.cav);
    if (c == by_id.end() || PhysicalLane(*c->second) != lane) continue;
    const VehicleState& cav = *c->second;
    const bool ahead = control::DirSign(hdv.dir) * (Centre(cav) - Centre(hdv)) > 0;
    if (!ahead) continue;
    const bool is_nearest = nearest != nullptr && nearest->id == cav.id;
    if (!is_nearest && GapAhead(hdv, cav) > s_.attribution_range) continue;
    if (!best || lc.time > best->second) best = std::make_pair(lc.cav, lc.time);  // the latest change
  }
  return best;
}

void SafetyMonitor::UpdateHardBrakes(double time, const Scene& previous, const Scene& scene, bool measured) {
  const auto before = ById(previous);
  // CAV lane changes of this step: `opposite` flipped between the two scenes.
  for (const VehicleState& v : scene) {
    if (!v.cav) continue;
    auto p = before.find(v.id);
    if (p != before.end() && p->second->opposite != v.opposite)
      lane_changes_.push_back({time, v.id, PhysicalLane(*p->second), PhysicalLane(v)});
  }
  lane_changes_.erase(std::remove_if(lane_changes_.begin(), lane_changes_.end(),
                                     [&](const LaneChange& lc) { return time - lc.time > s_.lane_change_window + kEps; }),
                      lane_changes_.end());
  // Hard brake: the speed drop of the step exceeds what the comfortable deceleration allows,
  //   v(t - dt) - v(t) > b dt + tolerance,
  // i.e. a mean deceleration over the step above b. Krauss at exactly `decel` (b dt per step,
  // up to rounding) is not hard; the tolerance absorbs floating-point rounding only.
  DropExpired(open_brakes_, brakes_, time, s_.step, s_.episode_gap);
  std::set<std::string> on_road;
  for (const VehicleState& v : scene) {
    on_road.insert(v.id);
    if (v.cav) continue;
    auto p = before.find(v.id);
    if (p == before.end()) continue;
    const double drop = p->second->speed - v.speed;
    if (!(drop > s_.hdv_comfort_decel * s_.step + s_.brake_tolerance)) continue;
    HardBrake& b = OpenEpisode(open_brakes_, brakes_, v.id, time, measured, [&](HardBrake& e) { e.hdv = v.id; });
    b.last = time;
    b.max_decel = std::max(b.max_decel, drop / s_.step);
    if (!b.cav_caused()) {
      if (auto c = Culprit(v, time, scene)) {
        b.cav = c->first;
        b.cav_lane_change_time = c->second;
      } else if (b.facing_cav.empty()) {
        // Facing an oncoming CAV in its lane, after the step or before it (a CAV that left the
        // HDV's lane in this very step made it brake all the same).
        for (const VehicleState* ahead : {NearestAhead(v, scene), NearestAhead(*p->second, previous)})
          if (b.facing_cav.empty() && ahead != nullptr && ahead->cav && ahead->dir != v.dir) b.facing_cav = ahead->id;
      }
    }
  }
  for (auto it = open_brakes_.begin(); it != open_brakes_.end();) {
    if (!on_road.count(it->first) || time - brakes_[it->second].last >= s_.episode_gap - kEps)
      it = open_brakes_.erase(it);
    else
      ++it;
  }
}

void SafetyMonitor::UpdateStandoffs(double time, const Scene& scene, bool measured) {
  DropExpired(open_standoffs_, standoffs_, time, s_.step, s_.episode_gap);
  std::set<std::string> on_road;
  for (const VehicleState& v : scene) {
    on_road.insert(v.id);
    if (!v.cav || !v.opposite || !(v.speed < s_.standoff_speed)) continue;
    Standoff& so = OpenEpisode(open_standoffs_, standoffs_, v.id, time, measured, [&](Standoff& e) { e.cav = v.id; });
    so.last = time;
    so.duration += s_.step;
  }
  for (auto it = open_standoffs_.begin(); it != open_standoffs_.end();) {
    if (!on_road.count(it->first) || time - standoffs_[it->second].last >= s_.episode_gap - kEps)
      it = open_standoffs_.erase(it);
    else
      ++it;
  }
}

void SafetyMonitor::Finish(double /*time*/) {
  open_conflicts_.clear();
  open_brakes_.clear();
  open_standoffs_.clear();
}

AttemptSafety SafetyMonitor::ForAttempt(const std::string& cav, double start, double end) const {
  AttemptSafety out;
  auto it = cav_ttc_.find(cav);
  if (it != cav_ttc_.end()) {
    const auto& samples = it->second;  // in time order
    auto from = std::lower_bound(samples.begin(), samples.end(), start - kEps,
                                 [](const std::pair<double, double>& s, double t) { return s.first < t; });
    for (; from != samples.end() && from->first <= end + kEps; ++from) out.min_ttc = std::min(out.min_ttc, from->second);
  }
  for (const ConflictEpisode& e : conflicts_)
    if (e.Involves(cav) && e.start <= end + kEps && e.last >= start - kEps) ++out.conflicts;
  for (const Standoff& so : standoffs_)
    if (so.cav == cav && so.start <= end + kEps && so.last >= start - kEps) ++out.standoffs;
  return out;
}

std::optional<double> SafetyMonitor::min_ttc() const {
  return std::isfinite(min_ttc_) ? std::optional<double>(min_ttc_) : std::nullopt;
}

nlohmann::json SafetyMonitor::Json() const {
  int own = 0, head_on = 0, brakes = 0, caused = 0, facing = 0, standoffs = 0;
  double standoff_s = 0, standoff_max = 0;
  for (const ConflictEpisode& e : conflicts_)
    if (e.measured) (e.kind == ConflictKind::kOwnLane ? own : head_on)++;
  for (const HardBrake& b : brakes_)
    if (b.measured) {
      ++brakes;
      caused += b.cav_caused();
      facing += b.cav_facing();
    }
  for (const Standoff& so : standoffs_)
    if (so.measured) {
      ++standoffs;
      standoff_s += so.duration;
      standoff_max = std::max(standoff_max, so.duration);
    }
  nlohmann::json j;
  j["ttc_threshold_s"] = s_.ttc_threshold;
  j["min_ttc_s"] = std::isfinite(min_ttc_) ? nlohmann::json(min_ttc_) : nlohmann::json(nullptr);
  j["conflicts"] = own + head_on;
  j["conflicts_own_lane"] = own;
  j["conflicts_head_on"] = head_on;
  j["hdv_hard_brakes"] = brakes;
  j["hdv_hard_brakes_cav_caused"] = caused;
  j["hdv_hard_brakes_cav_facing"] = facing;
  j["standoffs"] = standoffs;
  j["standoff_s"] = standoff_s;
  j["standoff_max_s"] = standoff_max;
  return j;
}

nlohmann::json SafetyMonitor::EventsJson() const {
  nlohmann::json out = nlohmann::json::array();
  for (const ConflictEpisode& e : conflicts_)
    out.push_back({{"event", "conflict"}, {"type", KindName(e.kind)}, {"start_s", e.start}, {"last_s", e.last},
                   {"a", e.a}, {"b", e.b}, {"min_ttc_s", e.min_ttc}, {"min_ttc_time_s", e.min_ttc_time},
                   {"measured", e.measured}});
  for (const HardBrake& b : brakes_) {
    nlohmann::json j = {{"event", "hdv_hard_brake"}, {"start_s", b.start}, {"last_s", b.last}, {"hdv", b.hdv},
                        {"max_decel_mps2", b.max_decel}, {"measured", b.measured}};
    j["cav"] = b.cav_caused() ? nlohmann::json(b.cav) : nlohmann::json(nullptr);
    if (b.cav_caused()) j["cav_lane_change_s"] = b.cav_lane_change_time;
    if (b.cav_facing()) j["facing_cav"] = b.facing_cav;
    out.push_back(std::move(j));
  }
  for (const Standoff& so : standoffs_)
    out.push_back({{"event", "standoff"}, {"start_s", so.start}, {"last_s", so.last}, {"cav", so.cav},
                   {"duration_s", so.duration}, {"measured", so.measured}});
  return out;
}

}  // namespace overtake::sim
