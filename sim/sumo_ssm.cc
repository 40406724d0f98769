#include "sim/sumo_ssm.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "formulation/time_grid.h"
#include "io/number_text.h"

namespace overtake::sim {
namespace {

// The value of attribute `name` in the element text `tag` (from '<' to '>'), or nullopt.
std::optional<std::string> Attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const size_t at = tag.find(key);
  if (at == std::string::npos) return std::nullopt;
  const size_t from = at + key.size();
  const size_t to = tag.find('"', from);
  if (to == std::string::npos) return std::nullopt;
  return tag.substr(from, to - from);
}

std::optional<double> Number(const std::optional<std::string>& text) {
  if (!text || text->empty() || *text == "NA") return std::nullopt;
  try {
    size_t used = 0;
    const double v = std::stod(*text, &used);
    if (used != text->size()) return std::nullopt;
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string Required(const std::string& tag, const std::string& name) {
  auto v = Attribute(tag, name);
  if (!v) throw std::runtime_error("SSM output: <conflict> without " + name + ": " + tag);
  return *v;
}

double RequiredNumber(const std::string& tag, const std::string& name) {
  auto v = Number(Required(tag, name));
  if (!v) throw std::runtime_error("SSM output: bad " + name + " in " + tag);
  return *v;
}

bool OwnLaneType(int t) { return t == 1 || t == 2 || t == 3 || t == 18; }

}  // namespace

std::vector<std::string> SsmSumoArguments(const std::filesystem::path& file, double ttc_threshold,
                                          double drac_threshold, double pet_threshold, double range) {
  return {"--device.ssm.measures", "TTC DRAC PET",
          "--device.ssm.thresholds", io::NumberText(ttc_threshold) + " " + io::NumberText(drac_threshold) + " " + io::NumberText(pet_threshold),
          "--device.ssm.range", io::NumberText(range),
          "--device.ssm.file", file.string()};
}

std::vector<std::string> EmergencyWarningArguments(double severity) {
  std::ostringstream text;  // "0.0001", not Num's "1e-04"
  text << severity;
  return {"--emergencydecel.warning-threshold", text.str()};
}

std::vector<std::string> SumoCrossCheckArguments(const std::filesystem::path& run_dir) {
  std::vector<std::string> args = SsmSumoArguments(run_dir / kSsmFileName);
  for (std::string& a : EmergencyWarningArguments()) args.push_back(std::move(a));
  return args;
}

std::vector<SsmEncounter> ParseSsmXml(const std::string& text) {
  std::vector<SsmEncounter> out;
  size_t pos = 0;
  while ((pos = text.find("<conflict ", pos)) != std::string::npos) {
    const size_t tag_end = text.find('>', pos);
    if (tag_end == std::string::npos) throw std::runtime_error("SSM output: unterminated <conflict>");
    const std::string tag = text.substr(pos, tag_end - pos + 1);
    SsmEncounter e;
    e.begin = RequiredNumber(tag, "begin");
    e.end = RequiredNumber(tag, "end");
    e.ego = Required(tag, "ego");
    e.foe = Required(tag, "foe");
    size_t body_end = text.find("</conflict>", tag_end);
    if (tag.size() >= 2 && tag[tag.size() - 2] == '/') body_end = tag_end;  // <conflict .../>
    if (body_end == std::string::npos) throw std::runtime_error("SSM output: <conflict> without </conflict>");
    const size_t m = text.find("<minTTC ", tag_end);
    if (m != std::string::npos && m < body_end) {
      const std::string min_tag = text.substr(m, text.find('>', m) - m + 1);
      e.min_ttc = Number(Attribute(min_tag, "value"));
      if (e.min_ttc) {
        e.min_ttc_time = Number(Attribute(min_tag, "time")).value_or(e.begin);
        e.min_ttc_type = static_cast<int>(Number(Attribute(min_tag, "type")).value_or(-1));
      }
    }
    out.push_back(std::move(e));
    pos = body_end;
  }
  return out;
}

std::optional<std::vector<SsmEncounter>> ReadSsmFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return ParseSsmXml(text.str());
}

SsmSummary SummarizeSsm(const std::vector<SsmEncounter>& encounters, double ttc_threshold, double measured_from) {
  SsmSummary s;
  // Qualifying records per unordered pair, as [begin, end] intervals with their type.
  std::map<std::pair<std::string, std::string>, std::vector<const SsmEncounter*>> by_pair;
  for (const SsmEncounter& e : encounters) {
    if (!e.min_ttc || !formulation::AtOrBefore(measured_from, e.min_ttc_time)) continue;
    ++s.records;
    s.min_ttc = std::min(s.min_ttc.value_or(*e.min_ttc), *e.min_ttc);
    if (*e.min_ttc > ttc_threshold) continue;
    by_pair[std::minmax(e.ego, e.foe)].push_back(&e);
  }
  for (auto& [pair, list] : by_pair) {
    std::sort(list.begin(), list.end(), [](const SsmEncounter* a, const SsmEncounter* b) { return a->begin < b->begin; });
    double group_end = -1e300;
    for (const SsmEncounter* e : list) {
      if (formulation::AtOrBefore(e->begin, group_end)) {  // the other vehicle's record of the same encounter
        group_end = std::max(group_end, e->end);
        continue;
      }
      group_end = e->end;
      ++s.conflicts;
      if (OwnLaneType(e->min_ttc_type))
        ++s.conflicts_own_lane;
      else if (e->min_ttc_type == 20)
        ++s.conflicts_head_on;
    }
  }
  return s;
}

nlohmann::json SsmJson(const SsmSummary& s) {
  nlohmann::json j;
  j["sumo_ssm_conflicts"] = s.conflicts;
  j["sumo_ssm_conflicts_own_lane"] = s.conflicts_own_lane;
  j["sumo_ssm_conflicts_head_on"] = s.conflicts_head_on;
  j["sumo_ssm_records"] = s.records;
  j["sumo_ssm_min_ttc_s"] = s.min_ttc ? nlohmann::json(*s.min_ttc) : nlohmann::json(nullptr);
  return j;
}

std::vector<SumoEmergencyBrake> ParseEmergencyBraking(const std::string& log_text) {
  std::vector<SumoEmergencyBrake> out;
  std::istringstream in(log_text);
  std::string line;
  auto after = [&](const std::string& key) -> std::optional<double> {
    const size_t at = line.find(key);
    if (at == std::string::npos) return std::nullopt;
    size_t end = at + key.size();
    while (end < line.size() && (std::isdigit(static_cast<unsigned char>(line[end])) || line[end] == '.' ||
                                 line[end] == '-' || line[end] == 'e' || line[end] == '+'))
      ++end;
    if (end > at + key.size() && line[end - 1] == '.') --end;  // the sentence's full stop
    return Number(line.substr(at + key.size(), end - at - key.size()));
  };
  while (std::getline(in, line)) {
    if (line.find("performs emergency braking") == std::string::npos) continue;
    const size_t q1 = line.find("Vehicle '");
    if (q1 == std::string::npos) continue;
    const size_t q2 = line.find('\'', q1 + 9);
    if (q2 == std::string::npos) continue;
    const auto time = after("time="), decel = after("decel="), wished = after("wished=");
    if (!time || !decel) continue;
    out.push_back({line.substr(q1 + 9, q2 - q1 - 9), *time, *decel, wished.value_or(0.0)});
  }
  return out;
}

int CountEmergencyBrakeEpisodes(const std::vector<SumoEmergencyBrake>& warnings,
                                const std::function<bool(const std::string&)>& counts, double measured_from,
                                double episode_gap) {
  std::map<std::string, double> last;  // vehicle -> time of its last warning
  int episodes = 0;
  for (const SumoEmergencyBrake& w : warnings) {
    if (!counts(w.vehicle)) continue;
    auto it = last.find(w.vehicle);
    const bool fresh = it == last.end() || formulation::AtOrBefore(episode_gap, w.time - it->second);
    if (fresh && formulation::AtOrBefore(measured_from, w.time)) ++episodes;
    last[w.vehicle] = w.time;
  }
  return episodes;
}

}  // namespace overtake::sim
