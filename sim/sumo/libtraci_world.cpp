// SumoWorld over libtraci: the same bridge (sim/sumo/backend.hpp) driving a separate
// sumo-gui process, for watching a run live (`bevsim run --gui`).
#include <libsumo/libtraci.h>
namespace sumo_api = libtraci;
#define BEVSIM_SUMO_BACKEND gui
#include "sim/sumo/backend.hpp"

#include <cstdlib>

namespace bevsim::detail {

std::unique_ptr<SumoBackend> make_gui_backend(const Scenario& scenario, int seed, const SumoOptions& options) {
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY"))
    throw Error("--gui: no display (DISPLAY is unset); run without --gui, or under a desktop or Xvfb");
  return std::make_unique<gui::Backend>(scenario, seed, options);
}

}  // namespace bevsim::detail
