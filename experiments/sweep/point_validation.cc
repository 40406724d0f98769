#include "experiments/sweep/point_validation.h"

#include <exception>
#include <set>

#include "config/config.h"
#include "sim/settings.h"
#include "solvers/backend_from_config.h"

namespace overtake::experiments {

void ValidatePoints(const SweepSpec& spec, const std::vector<SweepPoint>& points) {
  std::set<std::string> ids;
  for (const SweepPoint& point : points) {
    if (!ids.insert(point.id).second) {
      throw SweepError(spec.source.string() + ": two grid points share the id " + point.id);
    }
  }
  for (const SweepPoint& point : points) {
    try {
      config::Config config = config::Config::FromFile(spec.base);
      for (const std::string& s : PointOverrides(spec, point)) config.Set(s);
      sim::SettingsFromConfig(config);
      solvers::BackendFromConfig(config);
      config.RequireAllKnown();
    } catch (const std::exception& e) {
      throw SweepError(spec.source.string() + ": point " + point.id + ": " + e.what());
    }
  }
}

}  // namespace overtake::experiments
