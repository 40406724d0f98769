#include "experiments/sweep/sweep_manifest.h"

#include <fstream>

#include <nlohmann/json.hpp>

#include "experiments/sweep/toml_text.h"
#include "io/atomic_file.h"

namespace overtake::experiments {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "overtake-sweep/1";

json PointJson(const SweepPoint& point, const PointResult& result) {
  json values = json::object();
  for (const Assignment& a : point.values) values[a.key] = TomlTextToJson(a.value);
  return {{"id", point.id},           {"values", values},           {"status", ToString(result.status)},
          {"exit_code", result.exit_code}, {"wall_s", result.wall_s}, {"message", result.message}};
}

}  // namespace

void WriteSweepManifest(const std::filesystem::path& path, const SweepManifest& m) {
  json grid = json::array();
  const std::vector<std::string> labels = AxisLabels(m.spec.grid);
  for (std::size_t k = 0; k < m.spec.grid.size(); ++k) {
    json values = json::array();
    for (const std::string& v : m.spec.grid[k].values) values.push_back(TomlTextToJson(v));
    grid.push_back({{"key", m.spec.grid[k].key}, {"label", labels[k]}, {"values", values}});
  }
  json fixed = json::object();
  for (const Assignment& a : m.spec.fixed) fixed[a.key] = a.value;  // TOML text: may be an array
  json points = json::array();
  for (std::size_t i = 0; i < m.points.size(); ++i) points.push_back(PointJson(m.points[i], m.results.at(i)));
  const json doc = {{"format", kFormat},           {"sweep_file", m.spec.source.string()},
                    {"base", m.spec.base.string()}, {"grid", grid},
                    {"set", fixed},                {"points", points}};
  io::AtomicWriteFile(path, doc.dump(2) + "\n");
}

SweepManifest ReadSweepManifest(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw SweepError(path.string() + ": cannot open");
  SweepManifest m;
  try {
    const json doc = json::parse(in);
    if (doc.value("format", "") != kFormat) throw SweepError(path.string() + ": format: expected " + kFormat);
    m.spec.source = doc.at("sweep_file").get<std::string>();
    m.spec.base = doc.at("base").get<std::string>();
    for (const json& axis : doc.at("grid")) {
      GridAxis a{axis.at("key").get<std::string>(), {}};
      for (const json& v : axis.at("values")) a.values.push_back(JsonToTomlText(v));
      m.spec.grid.push_back(a);
    }
    for (const auto& [key, value] : doc.at("set").items()) m.spec.fixed.push_back({key, value.get<std::string>()});
    for (const json& p : doc.at("points")) {
      SweepPoint point{p.at("id").get<std::string>(), {}};
      for (const GridAxis& axis : m.spec.grid) point.values.push_back({axis.key, JsonToTomlText(p.at("values").at(axis.key))});
      m.points.push_back(point);
      PointResult r;
      r.status = PointStatusFromString(p.at("status").get<std::string>());
      r.exit_code = p.value("exit_code", 0);
      r.wall_s = p.value("wall_s", 0.0);
      r.message = p.value("message", "");
      m.results.push_back(r);
    }
  } catch (const json::exception& e) {
    throw SweepError(path.string() + ": " + e.what());
  }
  return m;
}

}  // namespace overtake::experiments
