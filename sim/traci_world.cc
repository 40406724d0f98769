// SumoWorld with SUMO as a sumo-gui process (`overtake simulate --gui`): the template of
// sim/sumo_api_world.h over libtraci, plus what only the GUI needs: the process, the CAV
// colours (sim/cav_colours.h) and screenshots.
#include <libsumo/libtraci.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <thread>

#include "formulation/time_grid.h"
#include "io/atomic_file.h"
#include "io/number_text.h"
#include "sim/cav_colours.h"
#include "sim/gui_process.h"
#include "sim/gui_settings.h"
#include "sim/sumo_api_world.h"

namespace overtake::sim {
namespace {

struct TraciApi {
  using Simulation = libtraci::Simulation;
  using Vehicle = libtraci::Vehicle;
  using VehicleType = libtraci::VehicleType;
};

constexpr const char* kView = "View #0";  // sumo-gui's first (only) view
constexpr double kConnectTimeout = 60.0;  // s for sumo-gui to load the road and accept TraCI

libsumo::TraCIColor Colour(Rgb c) { return libsumo::TraCIColor(c.r, c.g, c.b, 255); }

// Connects libtraci to the sumo-gui process listening on `port`. One attempt at a time
// (numRetries 0: libtraci's own retries print to stdout, which carries metrics.json), while
// the process still runs.
void Connect(int port, ChildProcess& process, const std::filesystem::path& log) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(kConnectTimeout);
  for (;;) {
    int status = 0;
    if (!process.Running(&status))
      throw std::runtime_error("--gui: sumo-gui exited (status " + std::to_string(status) +
                               ") before accepting the TraCI connection; see " + log.string());
    try {
      libtraci::Simulation::init(port, 0);
      return;
    } catch (const std::exception& e) {
      if (std::chrono::steady_clock::now() > until)
        throw std::runtime_error("--gui: no TraCI connection to sumo-gui on port " + std::to_string(port) + " within " +
                                 io::NumberText(kConnectTimeout) + " s (" + e.what() + "); see " + log.string());
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
}

class GuiWorld final : public SumoApiWorld<TraciApi> {
 public:
  GuiWorld(const SimulationSettings& settings, std::unique_ptr<ChildProcess> process, const GuiOptions& gui,
           const std::filesystem::path& run_dir)
      : SumoApiWorld<TraciApi>(settings),
        process_(std::move(process)),
        screenshot_every_(gui.screenshot_every),
        next_screenshot_(gui.screenshot_every),
        screenshot_dir_(run_dir / "gui") {
    libtraci::VehicleType::setColor(kHdvType, Colour(kHdvColour));
    libtraci::VehicleType::setColor(kCavType, Colour(CavColour(CavShown::kOwnLane)));
    if (screenshot_every_ > 0) std::filesystem::create_directories(screenshot_dir_);
  }
  // TraCI closes first, so that sumo-gui (--quit-on-end) exits before process_ waits for it.
  ~GuiWorld() override { Close(); }

  void Step() override {
    SumoApiWorld<TraciApi>::Step();
    // sumo-gui saves the picture of the view after the next step is drawn (SUMO's GUI.screenshot).
    if (screenshot_every_ > 0 && formulation::AtOrBefore(next_screenshot_, Time())) {
      char name[64];
      std::snprintf(name, sizeof(name), "screenshot_%07.1fs.png", Time());
      libtraci::GUI::screenshot(kView, (screenshot_dir_ / name).string());
      next_screenshot_ += screenshot_every_;
    }
  }

  void ShowCav(const std::string& id, CavShown state) override {
    auto [it, fresh] = shown_.try_emplace(id, state);
    if (!fresh && it->second == state) return;
    it->second = state;
    libtraci::Vehicle::setColor(id, Colour(CavColour(state)));
  }

 private:
  std::unique_ptr<ChildProcess> process_;
  double screenshot_every_, next_screenshot_;
  std::filesystem::path screenshot_dir_;
  std::map<std::string, CavShown> shown_;  // the colour set last, per CAV (one TraCI call per change)
};

}  // namespace

std::unique_ptr<SumoWorld> OpenGuiWorld(const std::vector<std::string>& arguments, const SimulationSettings& settings,
                                        const GuiOptions& gui, const std::filesystem::path& run_dir) {
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0')
    throw std::runtime_error("--gui: no X display (DISPLAY is not set); run on a desktop, over ssh -X, or under xvfb-run");
  // A write to a TraCI socket that sumo-gui closed (a refused connection attempt, the window
  // closed by hand) is then an exception naming the problem, not SIGPIPE ending this process.
  std::signal(SIGPIPE, SIG_IGN);
  const int port = FreeLocalPort();
  const std::filesystem::path settings_file = run_dir / kGuiSettingsFileName;
  io::AtomicWriteFile(settings_file, GuiSettingsXml());
  std::vector<std::string> argv = {gui.binary};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  for (std::string& a : GuiArguments(gui, port, settings_file)) argv.push_back(std::move(a));
  const std::filesystem::path log = run_dir / kGuiLogFileName;
  auto process = std::make_unique<ChildProcess>(argv, log);
  Connect(port, *process, log);
  try {
    return std::make_unique<GuiWorld>(settings, std::move(process), gui, run_dir);
  } catch (...) {
    libtraci::Simulation::close();
    throw;
  }
}

}  // namespace overtake::sim
