#include "experiments/sweep/point_status.h"

namespace overtake::experiments {

const char* ToString(PointStatus status) {
  switch (status) {
    case PointStatus::kPending: return "pending";
    case PointStatus::kRan: return "ran";
    case PointStatus::kSkipped: return "skipped";
    case PointStatus::kFailed: return "failed";
    case PointStatus::kStale: return "stale";
  }
  return "pending";
}

PointStatus PointStatusFromString(const std::string& text) {
  for (PointStatus s : {PointStatus::kRan, PointStatus::kSkipped, PointStatus::kFailed, PointStatus::kStale}) {
    if (text == ToString(s)) return s;
  }
  return PointStatus::kPending;
}

}  // namespace overtake::experiments
