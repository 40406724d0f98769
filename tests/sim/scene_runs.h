// Hand-built SUMO scenes run through the `overtake` binary, for the sim scene tests: each
// scene is a run of `overtake simulate` in its own process, read back from metrics.json,
// events.csv and trajectories.csv.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/temp_files.h"

namespace overtake::test_support {

namespace fs = std::filesystem;

// The scratch folder of this test process (one per process, temp_files.h).
inline fs::path TempRoot() { return ScratchFolder("overtake_scenes"); }


// Runs `overtake simulate` on `config` plus `sets` into TempRoot()/name; returns metrics.json
// (empty on a failed run).
inline nlohmann::json Simulate(const std::string& name, const std::vector<std::string>& sets,
                        const std::string& config = "experiments/configs/demo.toml") {
  const fs::path out = TempRoot() / name;
  const fs::path err = TempRoot() / (name + ".stderr");
  std::string cmd = std::string(OVERTAKE_BINARY) + " simulate --quiet --config '" + OVERTAKE_SOURCE_DIR + "/" +
                    config + "' --out '" + out.string() + "'";
  for (const std::string& s : sets) cmd += " --set '" + s + "'";
  cmd += " > /dev/null 2> '" + err.string() + "'";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << cmd << "\n" << ReadTextFile(err);
  if (rc != 0) return nlohmann::json::object();
  return nlohmann::json::parse(ReadTextFile(out / "metrics.json"));
}

// A CSV file as rows of column name -> cell.
inline std::vector<std::map<std::string, std::string>> ReadCsv(const fs::path& p) {
  std::vector<std::map<std::string, std::string>> rows;
  std::ifstream in(p);
  std::vector<std::string> header;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    if (header.empty()) {
      header = cells;
      continue;
    }
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(std::move(row));
  }
  return rows;
}

inline std::vector<std::map<std::string, std::string>> Events(const std::string& name) {
  return ReadCsv(TempRoot() / name / "events.csv");
}

// trajectories.csv, grouped by sample time.
constexpr double kLength = 5.0;  // every vehicle (HDVs, and CAVs at cav.length's default)
struct Sample {
  std::string id, type, dir;
  double pos = 0.0;  // front bumper along its own direction, m
  int lane = 0;      // its own frame: 0 own lane, 1 oncoming lane
  double speed = 0.0;
};
struct Trajectories {
  std::vector<double> times;
  std::vector<std::vector<Sample>> scenes;  // per time
};

inline Trajectories ReadTrajectories(const std::string& name) {
  Trajectories t;
  for (const auto& r : ReadCsv(TempRoot() / name / "trajectories.csv")) {
    const double time = std::stod(r.at("time_s"));
    if (t.times.empty() || time > t.times.back() + 1e-9) {
      t.times.push_back(time);
      t.scenes.emplace_back();
    }
    t.scenes.back().push_back({r.at("vehicle"), r.at("type"), r.at("direction"), std::stod(r.at("position_m")),
                               std::stoi(r.at("lane")), std::stod(r.at("speed_mps"))});
  }
  return t;
}

// The nearest vehicle ahead of `v` in its direction and physical lane (nullptr: none).
inline const Sample* Ahead(const Sample& v, const std::vector<Sample>& scene) {
  const Sample* best = nullptr;
  for (const Sample& o : scene)
    if (&o != &v && o.dir == v.dir && o.lane == v.lane && o.pos > v.pos && (!best || o.pos < best->pos)) best = &o;
  return best;
}
// The nearest vehicle behind `v` in its direction and physical lane (nullptr: none).
inline const Sample* Behind(const Sample& v, const std::vector<Sample>& scene) {
  const Sample* best = nullptr;
  for (const Sample& o : scene)
    if (&o != &v && o.dir == v.dir && o.lane == v.lane && o.pos < v.pos && (!best || o.pos > best->pos)) best = &o;
  return best;
}

// The scene is the one designed: SUMO inserts a vehicle only where it can stop behind its
// leader, and otherwise delays it silently (then it is not where the scene put it).
inline void ExpectAllPlacedAtStart(const Trajectories& t, size_t vehicles) {
  ASSERT_FALSE(t.scenes.empty());
  EXPECT_EQ(t.scenes.front().size(), vehicles) << "a vehicle of the scene was not inserted in the first step";
}

inline std::string Hdv(const std::string& dir, double pos, double speed) {
  std::ostringstream s;
  s << "\"hdv:" << dir << ":" << pos << ":" << speed << "\"";
  return s.str();
}
inline std::string Cav(double pos, double speed, const std::string& dir = "ab") {
  std::ostringstream s;
  s << "\"cav:" << dir << ":" << pos << ":" << speed << "\"";
  return s.str();
}
// traffic.scenario from entries.
inline std::string Scenario(const std::vector<std::string>& entries) {
  std::string s = "traffic.scenario=[";
  for (size_t i = 0; i < entries.size(); ++i) s += (i ? ", " : "") + entries[i];
  return s + "]";
}

inline std::vector<std::string> Concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Hand-built scenes: no random demand, every vehicle placed at t = 0, samples at every step.
inline std::vector<std::string> SceneSets(const std::vector<std::string>& entries, double duration,
                                   const std::vector<std::string>& more = {}) {
  std::vector<std::string> sets = {"sim.warmup=0", "traffic.flow=0", "sim.trajectory_interval=0.1",
                                   "sim.duration=" + std::to_string(duration), Scenario(entries)};
  sets.insert(sets.end(), more.begin(), more.end());
  return sets;
}

}  // namespace overtake::test_support
