// The SUMO side of the loop on time grids that are not exact in binary (formulation/time_grid.h,
// and tests/control/time_grid_test.cc for the controller stack): a period of whole steps, the
// warm-up window, attempts counted from it, and dumped instances named per period.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <unistd.h>

#include "formulation/instance.h"
#include "formulation/time_grid.h"
#include "io/output_folder.h"
#include "sim/attempt_outcomes.h"
#include "sim/metrics.h"
#include "sim/run_folder.h"
#include "sim/run_outputs.h"
#include "sim/settings.h"

namespace overtake::sim {
namespace {

// Period n's time as the closed loop makes it (formulation::StepTime), or as a running sum of
// steps (which falls below the decimal time: 8 x 0.1 summed is 0.7999999999999999).
double PeriodTime(long n, double ts, double step, bool summed = false) {
  const long steps = n * formulation::WholePeriods(ts, step);
  if (!summed) return formulation::StepTime(steps, step);
  double t = 0.0;
  for (long k = 0; k < steps; ++k) t += step;
  return t;
}

TEST(TimeGridSettings, APeriodOfWholeStepsIsValidAndOtherwiseNamed) {
  SimulationSettings s;
  for (auto [ts, step] : {std::pair{0.3, 0.1}, {0.6, 0.2}, {0.3, 0.05}, {0.7, 0.1}, {0.2, 0.05}}) {
    s.control.period = ts;
    s.run.step = step;
    std::string why;
    EXPECT_TRUE(s.IsValid(&why)) << ts << " / " << step << ": " << why;
  }
  s.control.period = 0.25;
  s.run.step = 0.1;
  std::string why;
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_EQ(why, "control.period: must be a multiple of sim.step");
}

TEST(TimeGridMetrics, WarmupStartsAtItsPeriodOnEveryGrid) {
  for (auto [ts, step] : {std::pair{0.3, 0.1}, {0.6, 0.05}, {0.4, 0.1}, {0.2, 0.1}}) {
    for (bool summed : {false, true}) {
      for (long w = 1; w < 200; ++w) {
        // As a config states it (a decimal: 0.9 at Ts = 0.3 is 2.9999999999999996 periods).
        char text[32];
        std::snprintf(text, sizeof text, "%.6g", static_cast<double>(w) * ts);
        const double warmup = std::stod(text);
        const std::string where = "Ts " + std::to_string(ts) + ", step " + std::to_string(step) +
                                  (summed ? " summed" : "") + ", warm-up " + text + " s";
        const Metrics metrics(warmup, 1000, step);
        const double first = PeriodTime(w, ts, step, summed), before_first = PeriodTime(w - 1, ts, step, summed);
        EXPECT_TRUE(metrics.Measuring(first)) << where;
        EXPECT_FALSE(metrics.Measuring(before_first)) << where;
        // An attempt that starts in the first measured period counts; one a period earlier does not.
        Attempt in, before;
        in.start = first;
        before.start = before_first;
        in.end = before.end = first + 5;
        in.outcome = before.outcome = "success";
        EXPECT_EQ(SummarizeAttempts({in, before}, warmup, 3).attempts, 1) << where;
      }
    }
  }
}

TEST(TimeGridDumps, EveryPeriodOfAFineGridGetsItsOwnInstanceFile) {
  const std::filesystem::path root = std::filesystem::temp_directory_path() /
                                     ("overtake-time-grid-" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root / "out");
  std::filesystem::create_directories(root / "dump");
  {
    RunOutputs outputs(root / "out", root / "dump", 1, 2000);
    for (long n = 0; n < 40; ++n) outputs.DumpInstance(PeriodTime(n, 0.05, 0.05), "cav.ab.1", "pass", formulation::Instance{});
  }
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(root / "dump")) {
    const std::string name = e.path().filename().string();
    names.insert(name);
    EXPECT_EQ(ClassifyDumpFolderEntry(name), io::EntryKind::kOwned) << name;
  }
  EXPECT_EQ(names.size(), 40u);
  EXPECT_EQ(names.count("t00000050_cav.ab.1_pass.json"), 1u);  // t = 0.05 s
  // Folders dumped before the names went to ms (t<0.1 s>) are still recognised.
  EXPECT_EQ(ClassifyDumpFolderEntry("t0002760_cav.ab.5_pass.json"), io::EntryKind::kOwned);
  EXPECT_EQ(ClassifyDumpFolderEntry("t002760_cav.ab.5_pass.json"), io::EntryKind::kForeign);
  EXPECT_EQ(ClassifyDumpFolderEntry("notes.json"), io::EntryKind::kForeign);
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace overtake::sim
