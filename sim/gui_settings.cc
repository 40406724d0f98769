#include "sim/gui_settings.h"

#include "io/number_text.h"

namespace overtake::sim {

std::string GuiSettingsXml() {
  return "<viewsettings>\n"
         "    <scheme name=\"overtake\">\n"
         "        <background backgroundColor=\"white\" showGrid=\"0\"/>\n"
         "        <edges laneEdgeMode=\"0\" laneShowBorders=\"1\" widthExaggeration=\"6\" minSize=\"1\"/>\n"
         "        <vehicles vehicleMode=\"0\" vehicleQuality=\"2\" vehicle_minSize=\"1\" vehicle_exaggeration=\"8\""
         " vehicle_constantSize=\"0\" showBlinker=\"0\"/>\n"
         "    </scheme>\n"
         "</viewsettings>\n";
}

std::vector<std::string> GuiArguments(const GuiOptions& gui, int port, const std::filesystem::path& settings_file) {
  return {"--remote-port", std::to_string(port), "--start", "true", "--quit-on-end", "true",
          "--delay", io::NumberText(gui.delay_ms), "--window-size", "1280,480",
          "--gui-settings-file", settings_file.string()};
}

}  // namespace overtake::sim
