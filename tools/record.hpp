// Recording SUMO runs as driving logs (`bevsim record`).
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>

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
  double ego_distance_m = 0.0;  // path length of the scenario's ego over the run
};

// Runs one scenario (expert ego, reactive background) and writes it to `writer` as one run,
// committed whole or not at all, with one scene per ego.
RecordStats record_item(LogWriter& writer, const SuiteItem& item, const RecordOptions& options);

// The (scenario, seed) pairs of the runs in the log at `path` that hold at least one scene, each
// with the content hash of the network it was recorded on; empty when the file does not exist.
// (A run without scenes is invisible to LogReader, so a re-run records it again: it adds frames
// but no training sample.)
std::map<std::pair<std::string, std::int64_t>, std::string> recorded_runs(const std::string& path);

}  // namespace bevsim::tools
