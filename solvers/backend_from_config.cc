#include "solvers/backend_from_config.h"

#include "solvers/registry.h"

namespace overtake::solvers {
namespace {

// A setting's value as TOML text for the resolved config: the subtree and a setting's default
// give a choice as its bare name (dense), which TOML reads only as a string ("dense").
std::string SettingToml(const SettingDescription& setting, const std::string& text) {
  return setting.type == "choice" ? config::TomlString(text) : text;
}

}  // namespace

std::unique_ptr<Backend> BackendFromConfig(config::Config& config, const std::string& backend_override) {
  const std::string requested = backend_override.empty()
                                    ? config.String("solver.backend", DefaultBackendName())
                                    : backend_override;
  const std::string name = CanonicalBackendName(requested);  // throws for an unknown name
  config.Record("solver.backend", config::TomlString(name));
  std::unique_ptr<Backend> chosen;
  for (const BackendInfo& info : ListBackends()) {
    const SettingValues values = config.Subtree("solver." + info.name);
    if (info.name != name) {
      if (!values.empty()) (void)Create(info.name, values);  // an unused table is still checked
      continue;
    }
    chosen = Create(info.name, values);
    for (const SettingDescription& s : info.settings) {
      const auto it = values.find(s.name);
      config.Record("solver." + name + "." + s.name, SettingToml(s, it == values.end() ? s.default_value : it->second));
    }
  }
  return chosen;
}

}  // namespace overtake::solvers
