#include "tests/support/scaling_scenes.h"

#include <stdexcept>
#include <string>

#include "tests/support/random_instance.h"

namespace overtake::test_support {

std::vector<int> DefaultScalingPoints(ScalingAxis axis) {
  if (axis == ScalingAxis::kVehicles) return {0, 1, 2, 4, 7, 10, 14};
  return {10, 20, 40, 80, 160};
}

formulation::Instance ScalingInstance(ScalingAxis axis, int value, std::uint64_t seed,
                                      const ScalingSceneOptions& options) {
  RandomInstanceOptions scene{.kind = SceneKind::kCountedTraffic, .weights = WeightChoice::kPaper};
  switch (axis) {
    case ScalingAxis::kHorizonFixedSeconds:
      scene.horizon = value;
      scene.dt = options.horizon_seconds / value;
      scene.max_vehicles = options.vehicles;
      break;
    case ScalingAxis::kHorizonFixedStep:
      scene.horizon = value;
      scene.dt = options.dt;
      scene.max_vehicles = options.vehicles;
      break;
    case ScalingAxis::kVehicles:
      scene.horizon = options.horizon;
      scene.dt = options.dt;
      scene.max_vehicles = value;
      break;
  }
  if (scene.horizon < 1) throw std::invalid_argument("ScalingInstance: H must be >= 1, got " + std::to_string(value));
  if (scene.max_vehicles < 0)
    throw std::invalid_argument("ScalingInstance: n must be >= 0, got " + std::to_string(scene.max_vehicles));
  return RandomInstance(seed, scene);
}

std::string_view ToString(ScalingAxis axis) {
  switch (axis) {
    case ScalingAxis::kHorizonFixedSeconds: return "horizon_fixed_seconds";
    case ScalingAxis::kHorizonFixedStep: return "horizon_fixed_step";
    case ScalingAxis::kVehicles: return "vehicles";
  }
  return "unknown";
}

std::optional<ScalingAxis> ScalingAxisFromString(std::string_view name) {
  for (ScalingAxis axis : AllScalingAxes())
    if (ToString(axis) == name) return axis;
  return std::nullopt;
}

std::vector<ScalingAxis> AllScalingAxes() {
  return {ScalingAxis::kHorizonFixedSeconds, ScalingAxis::kHorizonFixedStep, ScalingAxis::kVehicles};
}

}  // namespace overtake::test_support
