// Driving logs: SQLite databases of recorded SUMO runs, as nuPlan stores its logs.
//
// Layout (format version 1; `kLogFormatVersion`):
//   meta(key, value)          format_version, bevsim_version, created_at (UTC, ISO 8601)
//   run(id, scenario, seed, network_path, network_hash, dt, first_frame_id, frame_count,
//       created_at)           one SUMO run; its frames have ids first_frame_id + index
//   frame(id, run_id, idx, t) one tick of a run; t in s on the run's clock
//   actor_state(frame_id, actor_id, kind, x, y, yaw, speed, accel, length, width)
//                             every actor of a frame, the ego(s) included; primary key
//                             (frame_id, actor_id), so a frame's actors are stored together
//                             and read back sorted by id
//   signal_state(frame_id, lane_id, state)   primary key (frame_id, lane_id)
//   scene(id, run_id, ego_id, first_frame, last_frame, frame_count, duration)
//                             one ego's view of a run: frames [first_frame, last_frame]
//                             (indexes into the run, inclusive) with `ego_id` as the ego
//   scene_route(scene_id, edges)
//                             the navigation route of a scene's ego: SUMO's route of the vehicle
//                             when it was first seen, edge ids separated by single spaces (as in
//                             SUMO's own route files). Optional: logs written before it have no
//                             such table and scenes without a row have no route; both read as
//                             an empty SceneMeta::route (the table is not a format change, so
//                             older builds still read newer logs)
//
// Frames are stored once per *run*, not once per scene: with `--egos all` every vehicle that
// stays long enough is the ego of its own scene, and those scenes share one run's frames. A
// scene is a (run, ego, frame range) triple, so it costs one row. The scenario name, seed,
// network and dt of a scene are the run's; `SceneMeta` joins them in.
//
// Units and frames: SI (m, s, rad, m/s, m/s^2), world frame (SUMO network coordinates), poses
// are box centres, as in sim/world/world.hpp. `kind` is the `ActorKind` value and `state` the
// `SignalColor` value, as integers.
//
// Doubles are stored as 8-byte IEEE REAL values and read back bit for bit (-0.0 included).
// Tables are STRICT (each column's type is enforced on insert; see sim/log/schema.cpp), and the
// reader checks every value's type as it reads it, so logs made before the tables were STRICT
// read the same, and a value of the wrong type is an error naming the scene, frame and column.
// The map is not stored: it is rebuilt from the run's network file, and `check_network`
// refuses a file whose content hash differs from the recorded one.
//
// Durability: WAL journal while a writer has the log open (back to a rollback journal when the
// last writer closes, so that readers create no -wal or -shm files beside it), synchronous=NORMAL. Each run is one transaction (`begin_run` ..
// `commit_run`), so its frames and scenes become visible together or not at all; a process
// killed mid-run leaves the log as it was before `begin_run`. One writer at a time per file:
// a second writer waits for the first one's run to commit (up to 60 s, then it fails).
// Readers never wait. Threads: a LogWriter, a LogReader and the FrameCursors it made may be used
// by one thread at a time; give each thread (data-loader worker) its own LogReader.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sim/world/world.hpp"

namespace bevsim {

// The log layout this build writes and reads. A file with another version is refused.
inline constexpr int kLogFormatVersion = 1;

// What a run was recorded from.
struct RunInfo {
  std::string scenario;      // scenario name, e.g. "merge-03" (non-empty)
  std::int64_t seed = 0;     // SUMO --seed
  std::string network_path;  // the SUMO .net.xml the map is rebuilt from (non-empty)
  std::string network_hash;  // file_hash(network_path) at recording time (non-empty)
  double dt = 0.1;           // s, tick length (finite, > 0)

  // Throws bevsim::Error naming the bad field.
  void validate() const;
};

// A scene to add to the open run: `ego_id` is the ego of frames [first_frame, last_frame].
struct SceneInfo {
  SceneInfo() = default;
  SceneInfo(std::string ego, std::int64_t first, std::int64_t last, std::vector<std::string> edges = {})
      : ego_id(std::move(ego)), first_frame(first), last_frame(last), route(std::move(edges)) {}

  std::string ego_id;
  std::int64_t first_frame = 0;  // index into the run's frames, as returned by add_frame
  std::int64_t last_frame = 0;   // inclusive, >= first_frame
  std::vector<std::string> route;  // the ego's route (edge ids), or empty for none
};

// Lightweight description of a stored scene (no frames).
struct SceneMeta {
  std::int64_t id = 0;  // scene id, stable within the file
  std::int64_t run_id = 0;
  std::string scenario;
  std::int64_t seed = 0;
  std::string network_path;
  std::string network_hash;
  double dt = 0.1;               // s
  double duration_s = 0.0;       // s, t(last frame) - t(first frame)
  std::int64_t frame_count = 0;  // last_frame - first_frame + 1
  std::string ego_id;
  std::int64_t first_frame = 0;  // index into the run's frames
  std::int64_t last_frame = 0;   // inclusive
  std::vector<std::string> route;  // the ego's navigation route (edge ids); empty: not recorded
};

// The edges of a scene_route row ("a b c") and back. Edge ids are non-empty and hold no
// whitespace (SUMO's route files separate them by spaces too).
std::vector<std::string> split_route_edges(const std::string& edges);
std::string join_route_edges(const std::vector<std::string>& edges);

// Appends runs to a log file. Move-only. Destroying a writer with an open run rolls it back.
class LogWriter {
 public:
  // Creates the file (and its parent folders) or opens an existing log for appending. Throws
  // bevsim::Error naming the path and the reason: not a SQLite file, not a bevsim log, another
  // format version, or a SQLite failure. A file it created and could not make a log of (a full
  // disk) is removed.
  static LogWriter open(const std::string& path);

  LogWriter(LogWriter&&) noexcept;
  LogWriter& operator=(LogWriter&&) noexcept;
  ~LogWriter();

  // Starts a run (and its transaction). Throws if a run is already open or `run` is invalid.
  void begin_run(const RunInfo& run);
  // Appends one tick of the open run and returns its index in the run (0, 1, ...).
  // `frame.ego` is stored as an ordinary actor unless its id is empty (a run recorded without a
  // designated ego); `frame.actors` in any order. Which actor is the ego of a scene is decided
  // by `add_scene`. Throws bevsim::Error, storing nothing, on non-finite numbers, empty or
  // duplicate actor ids, duplicate signal lanes, or a t not after the previous frame's t.
  std::int64_t add_frame(const Frame& frame);
  // Adds a scene over frames already added to the open run and returns its id (valid once the
  // run commits). Throws if the range is outside the run or the ego is missing from any frame
  // of it.
  std::int64_t add_scene(const SceneInfo& scene);
  // Commits the open run: all its frames and scenes become visible at once.
  void commit_run();
  // Discards the open run, if any.
  void abort_run();
  // Appends every run and scene of another bevsim log (e.g. a worker's part file) in one
  // transaction, renumbering ids; all or nothing. Not while a run is open. Throws bevsim::Error
  // naming `other_path` if it is not a readable bevsim log of this format.
  void append_log(const std::string& other_path);

  // Sets a key of the meta table (for tools' own bookkeeping, e.g. the settings a run was
  // recorded with; the keys this header lists are the log's and refused). Not while a run is open.
  void set_meta(const std::string& key, const std::string& value);

  bool in_run() const;
  const std::string& path() const;

 private:
  struct Impl;
  explicit LogWriter(std::unique_ptr<Impl> impl);
  static LogWriter open_log(const std::string& path);  // open() without the clean-up
  std::unique_ptr<Impl> impl_;
};

// Streams the frames of one scene in order, one query for the whole range (never the whole
// database in memory). Each frame is as the scene's ego saw it: `ego` is the scene's ego,
// `actors` every other actor sorted by id, `signals` sorted by lane id, and `t` in s since the
// scene's first frame. The cursor keeps its log open; it may outlive the LogReader.
class FrameCursor {
 public:
  FrameCursor(FrameCursor&&) noexcept;
  FrameCursor& operator=(FrameCursor&&) noexcept;
  ~FrameCursor();

  // Fills `out` with the next frame and returns true, or returns false at the end. Throws
  // bevsim::Error on a corrupt log.
  bool next(Frame& out);
  // Frames left to read.
  std::int64_t remaining() const;

 private:
  friend class LogReader;
  struct Impl;
  explicit FrameCursor(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Read-only access to a log. Move-only; cheap to open (reads nothing but the meta table).
class LogReader {
 public:
  // Opens an existing log read-only. Throws bevsim::Error naming the path and the reason:
  // missing file, not a SQLite file (corrupt), not a bevsim log, another format version.
  static LogReader open(const std::string& path);

  LogReader(LogReader&&) noexcept;
  LogReader& operator=(LogReader&&) noexcept;
  ~LogReader();

  // Every committed scene, ordered by id. Throws bevsim::Error naming the scene when a value has
  // the wrong type or the scene does not lie inside its run.
  std::vector<SceneMeta> scenes() const;
  // Checks that every run with a scene has all its frames stored (ids first_frame_id ..
  // first_frame_id + frame_count - 1, one per index). Throws bevsim::Error naming the run and its
  // scenes otherwise. One pass over the frame index; `logs info` calls it so that it never
  // counts frames that are not there.
  void check_stored_frames() const;
  // One scene by id; throws bevsim::Error if there is none.
  SceneMeta scene(std::int64_t scene_id) const;
  // Frames [offset, offset + count) of a scene (count < 0: to the end). Throws bevsim::Error on
  // an unknown scene or a range outside it. `t` stays relative to the scene's first frame.
  FrameCursor frames(std::int64_t scene_id, std::int64_t offset = 0, std::int64_t count = -1) const;
  // All frames of a scene, in order.
  std::vector<Frame> read_scene_frames(std::int64_t scene_id) const;

  // Throws bevsim::Error naming both paths if the content hash of `network_path` differs from
  // the one recorded for `scene` (or the file cannot be read). Call before rebuilding the map.
  static void check_network(const SceneMeta& scene, const std::string& network_path);

  const std::string& path() const;
  // A key of the meta table (LogWriter::set_meta), or empty when the log has none.
  std::string meta(const std::string& key) const;
  // (run id, lane id) for every lane that a run's signal states name, each pair once (one scan
  // of the signal table).
  std::vector<std::pair<std::int64_t, std::string>> signal_lanes() const;
  std::string bevsim_version() const;  // the version that created the file
  std::string created_at() const;      // UTC, ISO 8601

 private:
  struct Impl;
  explicit LogReader(std::shared_ptr<Impl> impl);
  std::shared_ptr<Impl> impl_;
};

// The family of a scenario name: the name without a trailing '-' or '_' followed by digits
// ("merge-03" -> "merge", "town_12" -> "town"), or the name itself ("roundabout").
std::string scenario_family(const std::string& scenario);

// What `bevsim logs info` prints.
struct LogSummary {
  std::int64_t scene_count = 0;
  std::int64_t run_count = 0;  // runs that have at least one scene
  double driving_hours = 0.0;  // h, sum of scene durations
  std::int64_t scene_frames =
      0;  // sum of scene frame counts (a frame shared by k scenes counts k times)
  struct Family {
    std::int64_t scenes = 0;
    std::int64_t frames = 0;  // sum of the family's scene frame counts
    double hours = 0.0;       // h
  };
  std::map<std::string, Family> families;  // by scenario_family()
};

// Checks the stored frames first (LogReader::check_stored_frames).
LogSummary summarize_log(const LogReader& reader);

}  // namespace bevsim
