// Recording SUMO runs as driving logs (`bevsim record`).
#pragma once

#include <string>

#include "sim/log/log.hpp"
#include "sim/world/scenario.hpp"

namespace bevsim::tools {

struct RecordOptions {
  bool all_egos = true;      // every vehicle that stays long enough is the ego of its own scene
  double min_scene_s = 24.0; // s; shorter scenes are dropped (240 frames, as in the paper)
};

struct RecordStats {
  long frames = 0;  // frames written (one per tick of the run)
  long scenes = 0;  // scenes written
  double scene_hours = 0.0;  // h of driving in those scenes
};

// Runs one scenario (expert ego, reactive background) and writes it to `writer` as one run,
// committed whole or not at all, with one scene per ego.
RecordStats record_item(LogWriter& writer, const SuiteItem& item, const RecordOptions& options);

}  // namespace bevsim::tools
