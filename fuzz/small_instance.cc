#include "fuzz/small_instance.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <fuzzer/FuzzedDataProvider.h>

namespace overtake::fuzz {
namespace {

double In(FuzzedDataProvider& bytes, double lo, double hi) { return bytes.ConsumeFloatingPointInRange(lo, hi); }

// An objective weight: 0 or in [1e-3, 3]; the whole objective may then be scaled down (below).
// A positive γ1 below about 1e-5 beside a γ2 of order 1 with γ3 = 0 makes the node QP an almost
// flat LP in u on which the QP solver's proximal iterations (rho = 1e-4) stop at their cap (found
// by this fuzzer; README, "Fuzzing and sanitizers"): still excluded. An objective whose weights
// are all tiny is solved scaled (solvers/backend.h) and is decoded.
double Weight(FuzzedDataProvider& bytes) { return bytes.ConsumeBool() ? 0.0 : In(bytes, 1e-3, 3.0); }

// A vehicle moving along its own direction with constant acceleration `a` (speed >= 0); on the
// ego's axis an oncoming vehicle's position decreases.
formulation::Vehicle DecodeVehicle(FuzzedDataProvider& bytes, int p, int horizon, double dt) {
  formulation::Vehicle vehicle;
  vehicle.id = "v" + std::to_string(p);
  vehicle.lane = bytes.ConsumeBool() ? formulation::kOncomingLane : formulation::kOwnLane;
  vehicle.length = In(bytes, 3.0, 10.0);
  const double direction = vehicle.lane == formulation::kOncomingLane ? -1.0 : 1.0;
  const double a = In(bytes, -3.0, 3.0);
  vehicle.s = {In(bytes, -150.0, 300.0)};
  vehicle.v = {In(bytes, 0.0, 25.0)};
  for (int j = 1; j <= horizon; ++j) {
    vehicle.v.push_back(std::max(0.0, vehicle.v.back() + a * dt));
    vehicle.s.push_back(vehicle.s.back() + direction * dt * (vehicle.v[j - 1] + vehicle.v[j]) / 2.0);
  }
  return vehicle;
}

}  // namespace

formulation::Instance DecodeSmallInstance(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider bytes(data, size);
  formulation::Instance instance;
  instance.horizon = bytes.ConsumeIntegralInRange(1, kMaxSmallHorizon);
  instance.dt = In(bytes, 0.2, 1.0);
  instance.limits.v_max = In(bytes, 5.0, 30.0);
  instance.limits.a_max = In(bytes, 1.0, 6.0);
  instance.limits.a_min = In(bytes, -10.0, -1.0);
  instance.weights.speed = Weight(bytes);
  instance.weights.lane = Weight(bytes);
  instance.weights.smooth = Weight(bytes);
  instance.margins.nominal = In(bytes, 0.0, 15.0);
  instance.margins.velocity = In(bytes, 0.0, 15.0);
  instance.margins.accel = In(bytes, 0.0, 15.0);
  instance.margins.lane = In(bytes, 0.0, 15.0);
  instance.ego.s = 0.0;
  instance.ego.v = In(bytes, 0.0, 1.2 * instance.limits.v_max);
  instance.ego.lane = bytes.ConsumeBool() ? formulation::kOncomingLane : formulation::kOwnLane;
  instance.ego.length = In(bytes, 3.0, 8.0);
  const int n = bytes.ConsumeIntegralInRange(0, kMaxSmallVehicles);
  for (int p = 0; p < n; ++p) instance.vehicles.push_back(DecodeVehicle(bytes, p, instance.horizon, instance.dt));
  // Last, so the fields above decode as they did before: every weight times 10^-k, k in [3, 12]
  // (fuzz/known/flat_lp.json: γ1 = 8e-13).
  if (bytes.remaining_bytes() > 0 && bytes.ConsumeBool()) {
    const double f = std::pow(10.0, -In(bytes, 3.0, 12.0));
    instance.weights.speed *= f, instance.weights.lane *= f, instance.weights.smooth *= f;
  }
  return instance;
}

}  // namespace overtake::fuzz
