// Fuzzes the run config of `overtake simulate`: TOML loading, `--set` overrides and the
// validation of every key (config/config.h, sim::SettingsFromConfig, solvers::BackendFromConfig,
// Config::RequireAllKnown), in the order sim/run.cc applies them.
// Input: a TOML file; when a line reads exactly `#--set`, each line after it is one `--set`
// assignment (seeds in fuzz/corpus/run_config/).
// Properties: every reject is a config::ConfigError or solvers::SettingsError (the errors
// `overtake simulate` reports as a usage error, exit 2); an accepted config's resolved TOML
// (a run's config.toml, which reruns the run and which the reports read) is itself accepted,
// and after one pass through TOML (which may respell a number: 1e-06 as 9.9999999999999995e-07)
// resolving it again gives the same text.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include "config/config.h"
#include "fuzz/fuzz_check.h"
#include "sim/settings.h"
#include "solvers/backend_from_config.h"
#include "solvers/settings.h"

namespace {

using overtake::config::Config;
using overtake::fuzz::Fail;
using overtake::fuzz::Require;

constexpr std::string_view kSetMarker = "\n#--set\n";

struct RunConfigInput {
  std::string toml;
  std::vector<std::string> sets;
};

RunConfigInput SplitInput(std::string_view text) {
  RunConfigInput input;
  const std::size_t marker = text.find(kSetMarker);
  input.toml = std::string(text.substr(0, marker));
  if (marker == std::string_view::npos) return input;
  std::string_view rest = text.substr(marker + kSetMarker.size());
  while (!rest.empty()) {
    const std::size_t end = rest.find('\n');
    input.sets.emplace_back(rest.substr(0, end));
    rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
  }
  return input;
}

// The resolved TOML of `config` after every reader took its keys, as `overtake simulate` does.
std::string Resolve(Config& config) {
  overtake::sim::SettingsFromConfig(config);
  overtake::solvers::BackendFromConfig(config);
  config.RequireAllKnown();
  return config.ResolvedToml();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const RunConfigInput input = SplitInput(std::string_view(reinterpret_cast<const char*>(data), size));
  std::string resolved;
  try {
    Config config = Config::FromString(input.toml, "fuzz.toml");
    for (const std::string& s : input.sets) config.Set(s);
    resolved = Resolve(config);
  } catch (const overtake::config::ConfigError&) {
    return 0;  // clean rejects
  } catch (const overtake::solvers::SettingsError&) {
    return 0;
  } catch (const std::exception& e) {
    Fail(std::string("reject by a foreign exception: ") + e.what());
  }
  try {
    Config second = Config::FromString(resolved, "config.toml");
    const std::string again = Resolve(second);
    Config third = Config::FromString(again, "again.toml");
    Require(Resolve(third) == again, "the resolved config is no fixed point:\n" + again);
  } catch (const std::exception& e) {
    Fail(std::string("the resolved config is rejected: ") + e.what() + "\n" + resolved);
  }
  return 0;
}
