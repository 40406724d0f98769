// How `overtake simulate --gui` starts sumo-gui: its options beyond the run's SUMO options,
// and the view it opens with (a gui-settings file written into the run folder). SUMO-free.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sim/sumo_world.h"

namespace overtake::sim {

inline constexpr const char* kGuiSettingsFileName = "gui-settings.xml";
inline constexpr const char* kGuiLogFileName = "sumo-gui.log";

// The view: the whole 2 km road across the window (sumo-gui fits the network), on white, with
// lanes drawn 6 times and vehicles 8 times their width and length: at 0.6 px/m a 5 m car
// would be 3 px long and a 3.2 m lane 2 px wide.
std::string GuiSettingsXml();

// sumo-gui's options after the run's: TraCI port, start at once, quit when the run closes
// TraCI, the delay between steps, a 1280 x 480 window, the view of `settings_file`.
std::vector<std::string> GuiArguments(const GuiOptions& gui, int port, const std::filesystem::path& settings_file);

}  // namespace overtake::sim
