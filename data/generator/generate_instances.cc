// Writes the public instance set: `generate_instances [--out DIR] [--count N] [--seed S] [--kind K]`.
// Instance i is RandomInstance(seed + i) of the kind KindOf(i), or of kind K for every i
// (e.g. dense_platoons for data/dense/random), so any one file can be regenerated alone;
// data/instances/README.md gives the distribution.
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "formulation/instance_io.h"
#include "tests/support/infeasibility.h"
#include "tests/support/random_instance.h"

namespace {

using overtake::test_support::SceneKind;

// Every 13 instances: one infeasible by construction (i % 13 == 5), one hard (i % 13 == 9,
// alternating two-leaders and dense-oncoming), eleven traffic scenes.
SceneKind KindOf(int i) {
  if (i % 13 == 5) return SceneKind::kInfeasible;
  if (i % 13 == 9) return (i / 13) % 2 == 0 ? SceneKind::kTwoLeaders : SceneKind::kDenseOncoming;
  return SceneKind::kTraffic;
}

// Pretty at the top level, one line per vehicle: readable and small.
std::string Format(const nlohmann::json& instance) {
  std::ostringstream out;
  out << "{\n";
  bool first = true;
  for (const auto& [key, value] : instance.items()) {
    out << (first ? "" : ",\n") << " \"" << key << "\": ";
    first = false;
    if (key != "vehicles" || value.empty()) {
      out << value.dump();
      continue;
    }
    out << "[\n";
    for (std::size_t p = 0; p < value.size(); ++p) out << "  " << value[p].dump() << (p + 1 < value.size() ? ",\n" : "\n");
    out << " ]";
  }
  out << "\n}\n";
  return out.str();
}

struct Arguments {
  std::filesystem::path out = "data/instances";
  int count = 130;
  std::uint64_t seed = 20240;
  std::optional<SceneKind> kind;  // none: the data set's mix, KindOf(i)
};

std::optional<SceneKind> KindNamed(const std::string& name) {
  for (SceneKind kind : {SceneKind::kTraffic, SceneKind::kInfeasible, SceneKind::kTwoLeaders,
                         SceneKind::kDenseOncoming, SceneKind::kDensePlatoons, SceneKind::kCountedTraffic})
    if (overtake::test_support::ToString(kind) == name) return kind;
  return std::nullopt;
}

Arguments Parse(int argc, char** argv) {
  Arguments args;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) {
      std::cerr << "usage: generate_instances [--out DIR] [--count N] [--seed S] [--kind K]\n";
      std::exit(2);
    }
    const std::string value = argv[++i];
    if (flag == "--out") args.out = value;
    else if (flag == "--count") args.count = std::stoi(value);
    else if (flag == "--seed") args.seed = std::stoull(value);
    else if (flag == "--kind") {
      args.kind = KindNamed(value);
      if (!args.kind) {
        std::cerr << "generate_instances: --kind: unknown scene kind '" << value
                  << "' (expected traffic, infeasible, two_leaders, dense_oncoming, dense_platoons or counted_traffic)\n";
        std::exit(2);
      }
    }
    else {
      std::cerr << "generate_instances: unknown flag " << flag << "\n";
      std::exit(2);
    }
  }
  return args;
}

}  // namespace

int main(int argc, char** argv) {
  namespace ts = overtake::test_support;
  const Arguments args = Parse(argc, argv);
  std::filesystem::create_directories(args.out);
  std::map<std::string, int> kinds, vehicles, facts;
  for (int i = 0; i < args.count; ++i) {
    ts::RandomInstanceOptions options;
    options.kind = args.kind.value_or(KindOf(i));
    options.weights = ts::WeightChoice::kDataSet;
    const overtake::formulation::Instance instance = ts::RandomInstance(args.seed + i, options);
    nlohmann::json json = overtake::formulation::InstanceToJson(instance);
    // Unknown fields are ignored by readers; these say where the instance came from.
    json["scene"] = std::string(ts::ToString(options.kind));
    json["seed"] = args.seed + i;
    std::ostringstream name;
    name << "inst-" << std::setw(3) << std::setfill('0') << i << ".json";
    std::ofstream(args.out / name.str()) << Format(json);

    ++kinds[std::string(ts::ToString(options.kind))];
    ++vehicles[std::to_string(instance.vehicles.size())];
    if (instance.weights.smooth == 0.0) ++facts["weights.smooth = 0"];
    if (instance.weights.speed != 1.0 || instance.weights.lane != 2.0) ++facts["other weights"];
    if (instance.ego.lane == 1) ++facts["ego in the oncoming lane"];
    if (instance.ego.v > instance.limits.v_max) ++facts["ego above the speed limit"];
    if (ts::InfeasibilityWitness(instance) >= 0) ++facts["infeasibility witness"];
  }
  std::cout << args.count << " instances in " << args.out.string() << "\n";
  for (const auto* table : {&kinds, &vehicles, &facts})
    for (const auto& [what, n] : *table) std::cout << "  " << what << ": " << n << "\n";
  return 0;
}
