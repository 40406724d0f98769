// What a run folder (`overtake simulate --out DIR`) may hold. A run replaces an earlier run's
// files whole (it clears them first, so that a rerun of a killed run never mixes old and new
// files), keeps the files a sweep puts there for it, and refuses a folder with anything else.
#pragma once

#include <string>

#include "io/output_folder.h"

namespace overtake::sim {

// Owned: every file or folder a run writes (config.toml, metrics.json, timing.json, the CSVs,
// run.sumocfg, network/, SUMO's own outputs and logs, sumo-gui's files and gui/, the
// space-time figure `overtake report` draws there, a crashed run's core dump). Kept: the
// sweep's point.json and the run's stderr, simulate.log (the sweep opens it before the run
// starts). Foreign: the rest.
io::EntryKind ClassifyRunFolderEntry(const std::string& name);

// A --dump-instances folder: owned are dumped instances, "t<7 digits>_<cav>_<problem>.json"
// (RunOutputs::DumpInstance); foreign is the rest.
io::EntryKind ClassifyDumpFolderEntry(const std::string& name);

}  // namespace overtake::sim
