#include "solvers/registry.h"

#include <algorithm>
#include <cctype>

#include "solvers/bnb/bnb_backend.h"
#include "solvers/enumeration/enum_backend.h"
#include "solvers/registry_entry.h"
#include "solvers/rounding/ipopt_round_backend.h"
#include "solvers/rounding/nlopt_round_backend.h"

namespace overtake::solvers {
namespace {

// Every backend of the project, fastest exact one first.
const std::vector<RegistryEntry>& Entries() {
  static const std::vector<RegistryEntry> entries = {
      MakeEntry<bnb::BnbBackend>("bnb", "exact",
                                 "branch-and-bound over lanes and gaps, active-set QP relaxations"),
      MakeEntry<enumeration::EnumBackend>("enum", "exact when max_switches >= horizon",
                                          "lane sequences with at most max_switches switches, sides by B&B"),
      MakeEntry<rounding::IpoptRoundBackend>("ipopt-round", "heuristic",
                                             "big-M relaxation by Ipopt, rounding, active-set QP polish, repair"),
      MakeEntry<rounding::NloptRoundBackend>("nlopt-round", "heuristic",
                                             "big-M relaxation by NLopt SLSQP, rounding, active-set QP polish, repair"),
  };
  return entries;
}

bool SameName(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

const RegistryEntry& Find(std::string_view name) {
  for (const RegistryEntry& e : Entries())
    if (SameName(e.info.name, name)) return e;
  std::string known;
  for (const RegistryEntry& e : Entries()) known += (known.empty() ? "" : ", ") + e.info.name;
  throw SettingsError("solver.backend: unknown backend \"" + std::string(name) + "\" (known: " + known + ")");
}

}  // namespace

std::vector<BackendInfo> ListBackends() {
  std::vector<BackendInfo> out;
  for (const RegistryEntry& e : Entries()) out.push_back(e.info);
  return out;
}

std::unique_ptr<Backend> Create(std::string_view name, const SettingValues& values) {
  return Find(name).create(values);
}

std::string CanonicalBackendName(std::string_view name) { return Find(name).info.name; }

std::string DefaultBackendName() {
  const auto& entries = Entries();
  return entries.empty() ? std::string() : entries.front().info.name;
}

}  // namespace overtake::solvers
