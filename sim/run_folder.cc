#include "sim/run_folder.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <string_view>

#include "sim/gui_settings.h"
#include "sim/sumo_options.h"
#include "sim/sumo_outputs.h"
#include "sim/sumo_ssm.h"

namespace overtake::sim {

io::EntryKind ClassifyRunFolderEntry(const std::string& name) {
  static constexpr std::array<std::string_view, 13> kOwned = {
      "config.toml",     "metrics.json",    "timing.json",      "events.csv",      "solves.csv",
      "trajectories.csv", kSumoConfigFileName, "network",        "sumo-errors.log", kSsmFileName,
      kGuiSettingsFileName, kGuiLogFileName, "gui"};
  static constexpr std::array<std::string_view, 2> kKept = {"point.json", "simulate.log"};
  if (std::find(kOwned.begin(), kOwned.end(), name) != kOwned.end()) return io::EntryKind::kOwned;
  if (name == "space_time.png" || name == "space_time.svg") return io::EntryKind::kOwned;
  // A core dump of a run that crashed (kernel.core_pattern "core", with ulimit -c set): the
  // run's own leftover, cleared when the point is rerun.
  if (name == "core" || (name.rfind("core.", 0) == 0 && name.size() > 5 &&
                         std::all_of(name.begin() + 5, name.end(), [](unsigned char c) { return std::isdigit(c); })))
    return io::EntryKind::kOwned;
  for (const SumoOutputFile& f : kSumoOutputFiles)
    if (name == f.file) return io::EntryKind::kOwned;
  if (std::find(kKept.begin(), kKept.end(), name) != kKept.end()) return io::EntryKind::kKept;
  return io::EntryKind::kForeign;
}

io::EntryKind ClassifyDumpFolderEntry(const std::string& name) {
  // t<8 digits: ms>_..., or t<7 digits: 0.1 s>_... as dumped before the names went to ms.
  const auto digits_end = std::find_if(name.begin() + std::min<size_t>(name.size(), 1), name.end(),
                                       [](unsigned char c) { return !std::isdigit(c); });
  const long digits = digits_end - name.begin() - 1;
  const bool dumped = name.size() > 14 && name[0] == 't' && (digits == 7 || digits == 8) && *digits_end == '_' &&
                      name.compare(name.size() - 5, 5, ".json") == 0;
  return dumped ? io::EntryKind::kOwned : io::EntryKind::kForeign;
}

}  // namespace overtake::sim
