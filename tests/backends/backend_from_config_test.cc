// The resolved config that BackendFromConfig records (a run's config.toml) is TOML that the
// same readers accept again, for every backend and its choice settings (found by
// fuzz/run_config_fuzzer.cc: `qp = auto` was written unquoted, so a run's config.toml did not
// parse).
#include <string>

#include <gtest/gtest.h>

#include "config/config.h"
#include "solvers/backend_from_config.h"
#include "solvers/registry.h"

namespace overtake::solvers {
namespace {

std::string Resolve(config::Config& config) {
  BackendFromConfig(config);
  config.RequireAllKnown();
  return config.ResolvedToml();
}

TEST(BackendFromConfig, AChoiceSettingIsRecordedAsATomlString) {
  config::Config config = config::Config::FromString("[solver.bnb]\nqp = \"dense\"\n", "run.toml");
  const std::string resolved = Resolve(config);
  config::Config again = config::Config::FromString(resolved, "config.toml");  // threw: qp = dense is no TOML
  EXPECT_EQ(again.String("solver.bnb.qp", ""), "dense");
  EXPECT_EQ(again.String("solver.backend", ""), "bnb");
  EXPECT_EQ(Resolve(again), resolved);
}

// Every backend with its defaults: the resolved config reads back, and after one pass through
// TOML (which respells a recorded 1e-06 as 9.9999999999999995e-07) it is a fixed point.
TEST(BackendFromConfig, EveryBackendsResolvedConfigReadsBack) {
  for (const BackendInfo& info : ListBackends()) {
    config::Config first = config::Config::FromString("[solver]\nbackend = \"" + info.name + "\"\n", "run.toml");
    const std::string resolved = Resolve(first);
    config::Config second = config::Config::FromString(resolved, "config.toml");
    const std::string again = Resolve(second);
    config::Config third = config::Config::FromString(again, "again.toml");
    EXPECT_EQ(Resolve(third), again) << info.name;
  }
}

}  // namespace
}  // namespace overtake::solvers
