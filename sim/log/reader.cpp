// LogReader and FrameCursor: scenes and their frames read back from a log, checked as they
// are read (a missing frame, an out-of-range kind or a foreign file is an error naming it).
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <tuple>

#include "sim/log/log.hpp"
#include "sim/log/sqlite.hpp"
#include "sim/world/error.hpp"
#include "sim/world/io.hpp"

namespace bevsim {

using namespace log_detail;

namespace {

// What no SUMO actor can have: a size that is not positive (or beyond a road vehicle's), a
// speed beyond 1000 m/s, an acceleration beyond 1e6 m/s^2 (1000 m/s gained in SUMO's shortest
// step, 1 ms), a position beyond 1e10 m (SUMO's own "invalid" position, -2^30 m, stays inside)
// or a heading beyond 4 pi (the recorder wraps it to (-pi, pi]). Samples from such a row would
// be garbage. check_stored_frames tests the same bounds in SQL (actor_range_sql).
constexpr double kMaxLengthM = 100, kMaxWidthM = 20, kMaxSpeedMps = 1000, kMaxAccelMps2 = 1e6,
                 kMaxCoordinateM = 1e10, kMaxYawRad = 4 * M_PI;
bool within_actor_range(const Actor& a) {
  return a.length > 0 && a.length <= kMaxLengthM && a.width > 0 && a.width <= kMaxWidthM &&
         std::abs(a.speed) <= kMaxSpeedMps && std::abs(a.accel) <= kMaxAccelMps2 &&
         std::abs(a.pose.x) <= kMaxCoordinateM && std::abs(a.pose.y) <= kMaxCoordinateM &&
         std::abs(a.pose.yaw) <= kMaxYawRad;
}
std::string actor_range_sql() {
  char sql[512];
  std::snprintf(sql, sizeof sql,
                "length > 0 AND length <= %.17g AND width > 0 AND width <= %.17g AND abs(speed) <= %.17g AND "
                "abs(accel) <= %.17g AND abs(x) <= %.17g AND abs(y) <= %.17g AND abs(yaw) <= %.17g",
                kMaxLengthM, kMaxWidthM, kMaxSpeedMps, kMaxAccelMps2, kMaxCoordinateM, kMaxCoordinateM, kMaxYawRad);
  return sql;
}
constexpr const char* kActorRange =
    "out of any SUMO actor's range (size in (0, 100] x (0, 20] m, speed below 1000 m/s, acceleration below 1e6 "
    "m/s^2, position within 1e10 m, heading within 4 pi)";
std::string actor_range_problem(const Actor& a) {
  char values[256];
  std::snprintf(values, sizeof values, "x %g m, y %g m, yaw %g, length %g m, width %g m, speed %g m/s, accel %g m/s^2: ",
                a.pose.x, a.pose.y, a.pose.yaw, a.length, a.width, a.speed, a.accel);
  return values + std::string(kActorRange);
}

}  // namespace

struct LogReader::Impl {
  std::shared_ptr<Connection> c;
  std::string scene_query;  // scene_query(whether the log has routes)
  std::string bevsim_version;
  std::string created_at;
};

namespace {

// The scene query: 14 columns, and a 15th, the route's edges (NULL for a scene without one),
// in logs that have the scene_route table (logs written before it have none).
std::string scene_query(bool with_routes) {
  return std::string(
             "SELECT s.id, s.run_id, r.scenario, r.seed, r.network_path, r.network_hash, r.dt, "
             "s.duration, s.frame_count, s.ego_id, s.first_frame, s.last_frame, r.first_frame_id, "
             "r.frame_count") +
         (with_routes ? ", sr.edges FROM scene s JOIN run r ON r.id = s.run_id "
                        "LEFT JOIN scene_route sr ON sr.scene_id = s.id"
                      : " FROM scene s JOIN run r ON r.id = s.run_id");
}

// Fills `m` from a row of scene_query, after checking each value's type and that the scene lies
// inside its run, and returns the scene's first frame id. Throws bevsim::Error naming the scene.
std::int64_t scene_from_row(const Connection& c, sqlite3_stmt* s, SceneMeta& m) {
  static const char* const names[] = {"scene.id",
                                      "scene.run_id",
                                      "run.scenario",
                                      "run.seed",
                                      "run.network_path",
                                      "run.network_hash",
                                      "run.dt",
                                      "scene.duration",
                                      "scene.frame_count",
                                      "scene.ego_id",
                                      "scene.first_frame",
                                      "scene.last_frame",
                                      "run.first_frame_id",
                                      "run.frame_count"};
  enum Kind { integer, text, number };
  static const Kind kinds[] = {integer, integer, text, integer, text,    text,    number,
                               number,  integer, text, integer, integer, integer, integer};
  const std::string scene =
      "scene " + (holds_integer(s, 0) ? std::to_string(sqlite3_column_int64(s, 0)) : "?");
  auto corrupt = [&](const std::string& why) -> void {
    throw Error(c.path + ": corrupt log: " + scene + ": " + why);
  };
  for (int i = 0; i < 14; ++i) {
    const bool ok = kinds[i] == integer ? holds_integer(s, i)
                    : kinds[i] == text  ? holds_text(s, i)
                                        : holds_number(s, i);
    if (!ok)
      corrupt(std::string(names[i]) + " is " + storage_class_name(sqlite3_column_type(s, i)) +
              ", not " +
              (kinds[i] == integer ? "INTEGER"
               : kinds[i] == text  ? "TEXT"
                                   : "a number"));
  }
  m.id = sqlite3_column_int64(s, 0);
  m.run_id = sqlite3_column_int64(s, 1);
  m.scenario = column_text(s, 2);
  m.seed = sqlite3_column_int64(s, 3);
  m.network_path = column_text(s, 4);
  m.network_hash = column_text(s, 5);
  m.dt = sqlite3_column_double(s, 6);
  m.duration_s = sqlite3_column_double(s, 7);
  m.frame_count = sqlite3_column_int64(s, 8);
  m.ego_id = column_text(s, 9);
  m.first_frame = sqlite3_column_int64(s, 10);
  m.last_frame = sqlite3_column_int64(s, 11);
  const std::int64_t run_frames = sqlite3_column_int64(s, 13);
  if (m.scenario.empty() || m.ego_id.empty() || m.network_path.empty())
    corrupt("an empty scenario, ego id or network");
  // `record` only writes scenario names that are file names; others would reach output paths.
  if (const std::string why = file_name_problem(m.scenario); !why.empty())
    corrupt("run.scenario `" + m.scenario + "` " + why);
  if (!std::isfinite(m.dt) || m.dt <= 0.0)
    corrupt("run.dt " + std::to_string(m.dt) + " is not a positive tick");
  if (!std::isfinite(m.duration_s) || m.duration_s < 0.0)
    corrupt("duration " + std::to_string(m.duration_s) + " s");
  if (m.first_frame < 0 || m.last_frame < m.first_frame || m.last_frame >= run_frames)
    corrupt("frames [" + std::to_string(m.first_frame) + ", " + std::to_string(m.last_frame) +
            "] are not inside the run's " + std::to_string(run_frames) + " frames");
  if (m.frame_count != m.last_frame - m.first_frame + 1)
    corrupt("frame_count " + std::to_string(m.frame_count) + " does not match its frames [" +
            std::to_string(m.first_frame) + ", " + std::to_string(m.last_frame) + "]");
  // The duration is the time from the first frame to the last: a tick per frame, within a tick.
  if (std::fabs(m.duration_s - static_cast<double>(m.frame_count - 1) * m.dt) > m.dt)
    corrupt("duration " + std::to_string(m.duration_s) + " s does not match its " + std::to_string(m.frame_count) +
            " frames of " + std::to_string(m.dt) + " s");
  if (m.seed < 0) corrupt("run.seed " + std::to_string(m.seed) + " is negative (a SUMO seed is >= 0)");
  m.route.clear();
  if (sqlite3_column_count(s) > 14 && sqlite3_column_type(s, 14) != SQLITE_NULL) {
    if (!holds_text(s, 14))
      corrupt(std::string("scene_route.edges is ") + storage_class_name(sqlite3_column_type(s, 14)) + ", not TEXT");
    m.route = split_route_edges(column_text(s, 14));
    if (m.route.empty()) corrupt("scene_route.edges is empty");
    for (const std::string& edge : m.route)
      if (edge.empty() || edge.find_first_of(" \t\r\n") != std::string::npos)
        corrupt("scene_route.edges `" + column_text(s, 14) + "` is not edge ids separated by single spaces");
  }
  return sqlite3_column_int64(s, 12) + m.first_frame;
}

}  // namespace

struct FrameCursor::Impl {
  std::shared_ptr<Connection> c;  // first: outlives the statements
  Stmt frames, actors, signals;
  std::int64_t scene_id = 0;
  std::string ego_id;
  double t0 = 0.0;             // s, run-clock t of the scene's first frame
  std::int64_t next_id = 0;    // frame id of the next frame to return
  std::int64_t end_id = 0;     // one past the last frame id
  int actor_rc = SQLITE_DONE;  // result of the last step of `actors` (a row pending or done)
  int signal_rc = SQLITE_DONE;

  [[noreturn]] void corrupt(const std::string& what) const {
    throw Error(c->path + ": corrupt log: scene " + std::to_string(scene_id) + ": " + what);
  }
  // Column `col` of the current row as a finite number; `actor` names the row's actor ("" for a
  // frame row). Cheap on the good path: no string is built unless the value is bad.
  double real(sqlite3_stmt* st, int col, const char* column, std::int64_t frame_id,
              const std::string& actor) const {
    const double v = sqlite3_column_double(st, col);
    if (holds_number(st, col) && std::isfinite(v)) return v;
    corrupt("frame id " + std::to_string(frame_id) +
            (actor.empty() ? "" : ", actor '" + actor + "'") + ": " + column + " is " +
            (holds_number(st, col) ? "not finite"
                                   : std::string(storage_class_name(sqlite3_column_type(st, col))) +
                                         ", not a number"));
  }
  int step(const Stmt& s) const {
    const int rc = sqlite3_step(s.get());
    if (rc != SQLITE_ROW && rc != SQLITE_DONE)
      c->fail("cannot read scene " + std::to_string(scene_id));
    return rc;
  }
};

FrameCursor::FrameCursor(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
FrameCursor::FrameCursor(FrameCursor&&) noexcept = default;
FrameCursor& FrameCursor::operator=(FrameCursor&&) noexcept = default;
FrameCursor::~FrameCursor() = default;

std::int64_t FrameCursor::remaining() const { return impl_->end_id - impl_->next_id; }

bool FrameCursor::next(Frame& out) {
  Impl& k = *impl_;
  if (k.next_id >= k.end_id) return false;
  const std::int64_t id = k.next_id;
  if (k.step(k.frames) != SQLITE_ROW || sqlite3_column_int64(k.frames.get(), 0) != id)
    k.corrupt("frame id " + std::to_string(id) + " is missing");
  out.t = k.real(k.frames.get(), 1, "frame.t", id, {}) - k.t0;

  // The actor and signal queries run over the whole range in primary-key order; each call
  // consumes the rows of one frame id. Elements of `out` are overwritten in place so that their
  // strings keep their capacity from frame to frame.
  bool have_ego = false;
  std::size_t n_actors = 0;
  sqlite3_stmt* a = k.actors.get();
  while (k.actor_rc == SQLITE_ROW) {
    const std::int64_t fid = sqlite3_column_int64(a, 0);
    if (!holds_integer(a, 0) || !holds_text(a, 1) || !holds_integer(a, 2))
      k.corrupt("frame id " + std::to_string(id) +
                ": an actor row whose frame_id, actor_id or kind has the wrong type");
    if (fid < id) k.corrupt("actor rows out of order");
    if (fid > id) break;
    const auto* id_text = reinterpret_cast<const char*>(sqlite3_column_text(a, 1));
    const auto id_len = static_cast<std::size_t>(sqlite3_column_bytes(a, 1));
    const bool is_ego =
        id_text && k.ego_id.size() == id_len && std::memcmp(k.ego_id.data(), id_text, id_len) == 0;
    Actor* dst;
    if (is_ego) {
      dst = &out.ego;
      have_ego = true;
    } else {
      if (n_actors == out.actors.size()) out.actors.emplace_back();
      dst = &out.actors[n_actors++];
    }
    dst->id.assign(id_text ? id_text : "", id_len);
    const std::int64_t kind = sqlite3_column_int64(a, 2);
    if (kind < 0 || kind > static_cast<std::int64_t>(ActorKind::cyclist))
      k.corrupt("actor '" + dst->id + "' has kind " + std::to_string(kind));
    dst->kind = static_cast<ActorKind>(kind);
    dst->pose.x = k.real(a, 3, "actor_state.x", id, dst->id);
    dst->pose.y = k.real(a, 4, "actor_state.y", id, dst->id);
    dst->pose.yaw = k.real(a, 5, "actor_state.yaw", id, dst->id);
    dst->speed = k.real(a, 6, "actor_state.speed", id, dst->id);
    dst->accel = k.real(a, 7, "actor_state.accel", id, dst->id);
    dst->length = k.real(a, 8, "actor_state.length", id, dst->id);
    dst->width = k.real(a, 9, "actor_state.width", id, dst->id);
    if (!within_actor_range(*dst))
      k.corrupt("frame id " + std::to_string(id) + ", actor '" + dst->id + "': " + actor_range_problem(*dst));
    k.actor_rc = k.step(k.actors);
  }
  out.actors.resize(n_actors);
  if (!have_ego) k.corrupt("ego '" + k.ego_id + "' is missing from frame id " + std::to_string(id));

  std::size_t n_signals = 0;
  sqlite3_stmt* s = k.signals.get();
  while (k.signal_rc == SQLITE_ROW) {
    const std::int64_t fid = sqlite3_column_int64(s, 0);
    if (!holds_integer(s, 0) || !holds_text(s, 1) || !holds_integer(s, 2))
      k.corrupt("frame id " + std::to_string(id) +
                ": a signal row whose frame_id, lane_id or state has the wrong type");
    if (fid < id) k.corrupt("signal rows out of order");
    if (fid > id) break;
    if (n_signals == out.signals.size()) out.signals.emplace_back();
    SignalState& dst = out.signals[n_signals++];
    const auto* lane = reinterpret_cast<const char*>(sqlite3_column_text(s, 1));
    dst.lane_id.assign(lane ? lane : "", static_cast<std::size_t>(sqlite3_column_bytes(s, 1)));
    const std::int64_t state = sqlite3_column_int64(s, 2);
    if (state < 0 || state > static_cast<std::int64_t>(SignalColor::green))
      k.corrupt("signal of lane '" + dst.lane_id + "' has state " + std::to_string(state));
    dst.color = static_cast<SignalColor>(state);
    k.signal_rc = k.step(k.signals);
  }
  out.signals.resize(n_signals);
  ++k.next_id;
  return true;
}

LogReader::LogReader(std::shared_ptr<Impl> impl) : impl_(std::move(impl)) {}
LogReader::LogReader(LogReader&&) noexcept = default;
LogReader& LogReader::operator=(LogReader&&) noexcept = default;
LogReader::~LogReader() = default;

LogReader LogReader::open(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path.empty()) throw Error("cannot open log: the path is empty");
  if (!fs::exists(path, ec)) throw Error(path + ": cannot open log: " + not_found_reason(path, "no such file"));
  if (!fs::is_regular_file(path, ec)) throw Error(path + ": cannot open log: not a regular file");
  check_sqlite_header(path);
  auto impl = std::make_shared<Impl>();
  // A log in WAL mode needs its -shm file to be read, which SQLite cannot create in a read-only
  // folder (a mounted dataset, an archive). A log that was closed properly has no -wal file, so
  // it is read as an immutable file there.
  const fs::path folder = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : fs::path(".");
  if (::access(folder.c_str(), W_OK) != 0 && !fs::exists(path + "-shm", ec)) {
    if (fs::exists(path + "-wal", ec))
      throw Error(path + ": cannot read log: its folder is read-only, and SQLite must create " + path +
                  "-shm to read the -wal file beside it; copy both to a writable folder");
    std::string uri = "file:";
    for (const unsigned char ch : fs::absolute(path, ec).string()) {
      if (std::isalnum(ch) || std::strchr("/-_.~", ch)) {
        uri += static_cast<char>(ch);
      } else {
        char hex[4];
        std::snprintf(hex, sizeof hex, "%%%02X", ch);
        uri += hex;
      }
    }
    impl->c = open_connection(uri + "?immutable=1", SQLITE_OPEN_READONLY | SQLITE_OPEN_URI);
    impl->c->path = path;
  } else {
    impl->c = open_connection(path, SQLITE_OPEN_READONLY);
  }
  const auto meta = read_meta(*impl->c);
  const auto get = [&](const char* key) {
    const auto it = meta.find(key);
    return it == meta.end() ? std::string() : it->second;
  };
  impl->bevsim_version = get("bevsim_version");
  impl->created_at = get("created_at");
  {
    Stmt has_routes(*impl->c, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'scene_route'");
    impl->scene_query = scene_query(sqlite3_step(has_routes.get()) == SQLITE_ROW &&
                                    sqlite3_column_int64(has_routes.get(), 0) > 0);
  }
  // Preparing the queries checks that every table and column is there.
  Stmt(*impl->c, impl->scene_query.c_str());
  Stmt(*impl->c, "SELECT id, t FROM frame");
  Stmt(*impl->c,
       "SELECT frame_id, actor_id, kind, x, y, yaw, speed, accel, length, width "
       "FROM actor_state");
  Stmt(*impl->c, "SELECT frame_id, lane_id, state FROM signal_state");
  return LogReader(std::move(impl));
}

std::vector<std::pair<std::int64_t, std::string>> LogReader::signal_lanes() const {
  const Connection& c = *impl_->c;
  Stmt q(c, "SELECT DISTINCT f.run_id, s.lane_id FROM signal_state s JOIN frame f ON f.id = s.frame_id");
  std::vector<std::pair<std::int64_t, std::string>> lanes;
  int rc;
  while ((rc = sqlite3_step(q.get())) == SQLITE_ROW)
    lanes.emplace_back(sqlite3_column_int64(q.get(), 0), column_text(q.get(), 1));
  if (rc != SQLITE_DONE) c.fail("cannot list the signal lanes");
  return lanes;
}

std::vector<SceneMeta> LogReader::scenes() const {
  const Connection& c = *impl_->c;
  Stmt q(c, (impl_->scene_query + " ORDER BY s.id").c_str());
  std::vector<SceneMeta> out;
  int rc;
  while ((rc = sqlite3_step(q.get())) == SQLITE_ROW) {
    out.emplace_back();
    scene_from_row(c, q.get(), out.back());
  }
  if (rc != SQLITE_DONE) c.fail("cannot list scenes");
  // The recorder writes one scene per ego and stretch of a run; two scenes of the same ego over
  // the same frames would count those frames twice.
  std::vector<const SceneMeta*> order;
  for (const SceneMeta& m : out) order.push_back(&m);
  std::sort(order.begin(), order.end(), [](const SceneMeta* a, const SceneMeta* b) {
    return std::tie(a->run_id, a->ego_id, a->first_frame, a->id) < std::tie(b->run_id, b->ego_id, b->first_frame, b->id);
  });
  for (std::size_t i = 1; i < order.size(); ++i) {
    const SceneMeta& a = *order[i - 1];
    const SceneMeta& b = *order[i];
    if (a.run_id == b.run_id && a.ego_id == b.ego_id && b.first_frame <= a.last_frame)
      throw Error(c.path + ": corrupt log: scenes " + std::to_string(a.id) + " and " + std::to_string(b.id) +
                  " both hold ego '" + a.ego_id + "' of run " + std::to_string(a.run_id) + " over frames " +
                  std::to_string(b.first_frame) + ".." + std::to_string(std::min(a.last_frame, b.last_frame)));
  }
  return out;
}

SceneMeta LogReader::scene(std::int64_t scene_id) const {
  const Connection& c = *impl_->c;
  Stmt q(c, (impl_->scene_query + " WHERE s.id = ?1").c_str());
  q.integer(1, scene_id);
  SceneMeta m;
  const int rc = sqlite3_step(q.get());
  if (rc == SQLITE_DONE) throw Error(c.path + ": no scene with id " + std::to_string(scene_id));
  if (rc != SQLITE_ROW) c.fail("cannot read scene " + std::to_string(scene_id));
  scene_from_row(c, q.get(), m);
  return m;
}

void LogReader::check_stored_frames() const {
  const Connection& c = *impl_->c;
  Stmt q(c,
         "SELECT r.id, r.scenario, r.seed, r.first_frame_id, r.frame_count, count(f.id), "
         "min(f.id), max(f.id), "
         "min(f.idx), max(f.idx), (SELECT group_concat(s.id) FROM scene s WHERE s.run_id = r.id) "
         "FROM run r LEFT JOIN frame f ON f.run_id = r.id "
         "WHERE r.id IN (SELECT run_id FROM scene) GROUP BY r.id ORDER BY r.id");
  int rc;
  while ((rc = sqlite3_step(q.get())) == SQLITE_ROW) {
    sqlite3_stmt* s = q.get();
    for (int i : {0, 2, 3, 4, 5})
      if (!holds_integer(s, i))
        throw Error(c.path + ": corrupt log: run " + column_text(s, 0) +
                    ": a column of the run has the wrong type");
    const std::int64_t first = sqlite3_column_int64(s, 3), expected = sqlite3_column_int64(s, 4);
    const std::int64_t stored = sqlite3_column_int64(s, 5);
    const bool whole = stored == expected &&
                       (expected == 0 || (sqlite3_column_int64(s, 6) == first &&
                                          sqlite3_column_int64(s, 7) == first + expected - 1 &&
                                          sqlite3_column_int64(s, 8) == 0 &&
                                          sqlite3_column_int64(s, 9) == expected - 1));
    if (!whole)
      throw Error(c.path + ": corrupt log: run " + column_text(s, 0) + " (scenario " +
                  column_text(s, 1) + ", seed " + column_text(s, 2) + ") should have " +
                  std::to_string(expected) + " frames (ids " + std::to_string(first) + ".." +
                  std::to_string(first + expected - 1) + "), but " +
                  (stored == expected ? std::string("their ids or indexes are out of place")
                                      : std::to_string(stored) + " are stored") +
                  "; its scenes " + column_text(s, 10) + " cannot be read");
  }
  if (rc != SQLITE_DONE) c.fail("cannot check the stored frames");

  // Time runs forward within a run, one tick at a time: a run records every tick, so a gap is
  // frames that went missing.
  Stmt order(c,
             "SELECT f.run_id, f.idx, f.t, g.t, r.dt, g.t > f.t FROM frame f JOIN frame g ON g.run_id = f.run_id AND "
             "g.idx = f.idx + 1 JOIN run r ON r.id = f.run_id WHERE NOT (abs((g.t - f.t) - r.dt) <= 1e-6 * r.dt) "
             "LIMIT 1");
  if ((rc = sqlite3_step(order.get())) == SQLITE_ROW) {
    sqlite3_stmt* o = order.get();
    throw Error(c.path + ": corrupt log: run " + column_text(o, 0) + ": frame " +
                std::to_string(sqlite3_column_int64(o, 1) + 1) + " (t = " + column_text(o, 3) + " s) " +
                (sqlite3_column_int(o, 5) != 0 ? "is not one tick of " + column_text(o, 4) + " s after"
                                               : std::string("does not come after")) +
                " frame " + column_text(o, 1) + " (t = " + column_text(o, 2) + " s)");
  }
  if (rc != SQLITE_DONE && rc != SQLITE_ROW) c.fail("cannot check the frame times");
  // An actor keeps its kind through a run (SUMO never changes a vehicle's class into a person).
  Stmt kinds(c,
             "SELECT f.run_id, a.actor_id FROM actor_state a JOIN frame f ON f.id = a.frame_id GROUP BY f.run_id, "
             "a.actor_id HAVING min(a.kind) <> max(a.kind) LIMIT 1");
  if ((rc = sqlite3_step(kinds.get())) == SQLITE_ROW)
    throw Error(c.path + ": corrupt log: run " + column_text(kinds.get(), 0) + ": actor '" +
                column_text(kinds.get(), 1) + "' changes its kind between frames");
  if (rc != SQLITE_DONE && rc != SQLITE_ROW) c.fail("cannot check the actors' kinds");
  // Every value finite (SQLite keeps inf: above DBL_MAX), and none that no SUMO actor can have
  // (within_actor_range). One scan of the table for both.
  Stmt values(c,
              ("SELECT frame_id, actor_id, x, y, yaw, length, width, speed, accel, max(abs(x), abs(y), abs(yaw), "
               "abs(speed), abs(accel), abs(length), abs(width)) > 1.7976931348623157e308 FROM actor_state WHERE "
               "max(abs(x), abs(y), abs(yaw), abs(speed), abs(accel), abs(length), abs(width)) > "
               "1.7976931348623157e308 OR NOT (" +
               actor_range_sql() + ") LIMIT 1")
                  .c_str());
  if ((rc = sqlite3_step(values.get())) == SQLITE_ROW) {
    sqlite3_stmt* v = values.get();
    const std::string row = c.path + ": corrupt log: frame id " + column_text(v, 0) + ", actor '" + column_text(v, 1) + "': ";
    if (sqlite3_column_int(v, 9) != 0) throw Error(row + "a value of actor_state is not finite");
    throw Error(row + "x " + column_text(v, 2) + " m, y " + column_text(v, 3) + " m, yaw " + column_text(v, 4) +
                ", length " + column_text(v, 5) + " m, width " + column_text(v, 6) + " m, speed " +
                column_text(v, 7) + " m/s, accel " + column_text(v, 8) + " m/s^2: " + kActorRange);
  }
  if (rc != SQLITE_DONE && rc != SQLITE_ROW) c.fail("cannot check the actor states");
  // Every frame of a scene holds its ego (the frame reader refuses one without, for the frames it
  // reads).
  Stmt egos(c,
            "SELECT s.id, s.ego_id, f.id FROM scene s JOIN frame f ON f.run_id = s.run_id AND f.idx BETWEEN "
            "s.first_frame AND s.last_frame WHERE NOT EXISTS (SELECT 1 FROM actor_state a WHERE a.frame_id = f.id AND "
            "a.actor_id = s.ego_id) LIMIT 1");
  if ((rc = sqlite3_step(egos.get())) == SQLITE_ROW)
    throw Error(c.path + ": corrupt log: scene " + column_text(egos.get(), 0) + ": ego '" + column_text(egos.get(), 1) +
                "' is missing from frame id " + column_text(egos.get(), 2));
  if (rc != SQLITE_DONE && rc != SQLITE_ROW) c.fail("cannot check the scenes' egos");
}

FrameCursor LogReader::frames(std::int64_t scene_id, std::int64_t offset,
                              std::int64_t count) const {
  const Connection& c = *impl_->c;
  SceneMeta m;
  std::int64_t first_id;
  {
    Stmt q(c, (impl_->scene_query + " WHERE s.id = ?1").c_str());
    q.integer(1, scene_id);
    const int rc = sqlite3_step(q.get());
    if (rc == SQLITE_DONE) throw Error(c.path + ": no scene with id " + std::to_string(scene_id));
    if (rc != SQLITE_ROW) c.fail("cannot read scene " + std::to_string(scene_id));
    first_id = scene_from_row(c, q.get(), m);
  }
  if (count < 0) count = m.frame_count - offset;
  if (offset < 0 || count < 0 || offset + count > m.frame_count)
    throw Error(c.path + ": scene " + std::to_string(scene_id) + ": frames [" +
                std::to_string(offset) + ", " + std::to_string(offset + count) +
                ") are not inside its " + std::to_string(m.frame_count) + " frames");

  auto k = std::make_unique<FrameCursor::Impl>();
  k->c = impl_->c;
  k->scene_id = scene_id;
  k->ego_id = m.ego_id;
  k->next_id = first_id + offset;
  k->end_id = first_id + offset + count;
  {
    Stmt t0(c, "SELECT t FROM frame WHERE id = ?1");
    t0.integer(1, first_id);
    if (sqlite3_step(t0.get()) != SQLITE_ROW) k->corrupt("its first frame is missing");
    k->t0 = k->real(t0.get(), 0, "frame.t", first_id, {});
  }
  k->frames = Stmt(c, "SELECT id, t FROM frame WHERE id >= ?1 AND id < ?2 ORDER BY id");
  k->actors = Stmt(c,
                   "SELECT frame_id, actor_id, kind, x, y, yaw, speed, accel, length, width "
                   "FROM actor_state WHERE frame_id >= ?1 AND frame_id < ?2 "
                   "ORDER BY frame_id, actor_id");
  k->signals = Stmt(c,
                    "SELECT frame_id, lane_id, state FROM signal_state "
                    "WHERE frame_id >= ?1 AND frame_id < ?2 ORDER BY frame_id, lane_id");
  for (const Stmt* s : {&k->frames, &k->actors, &k->signals}) {
    s->integer(1, k->next_id);
    s->integer(2, k->end_id);
  }
  if (count > 0) {
    k->actor_rc = k->step(k->actors);
    k->signal_rc = k->step(k->signals);
  }
  return FrameCursor(std::move(k));
}

std::vector<Frame> LogReader::read_scene_frames(std::int64_t scene_id) const {
  FrameCursor cursor = frames(scene_id);
  std::vector<Frame> out(static_cast<std::size_t>(cursor.remaining()));
  for (Frame& f : out) cursor.next(f);
  return out;
}

void LogReader::check_network(const SceneMeta& scene, const std::string& network_path) {
  // The path comes from the log: a device, a FIFO or a file of many gigabytes would hang the
  // read below or fill the memory.
  constexpr std::uintmax_t kMaxNetworkBytes = std::uintmax_t{2} << 30;  // 2 GiB, far above any SUMO network
  std::error_code ec;
  if (!std::filesystem::is_regular_file(network_path, ec))
    throw Error(network_path + ": " +
                (std::filesystem::exists(network_path, ec) ? "not a regular file (a FIFO, device or folder)"
                                                           : not_found_reason(network_path, "no such file")) +
                "; scene " + std::to_string(scene.id) + " names it as its SUMO network (run.network_path)");
  if (const std::uintmax_t size = std::filesystem::file_size(network_path, ec); !ec && size > kMaxNetworkBytes)
    throw Error(network_path + ": " + std::to_string(size) + " bytes, more than the 2 GiB of any network bevsim reads; "
                "scene " + std::to_string(scene.id) + " names it as its SUMO network (run.network_path)");
  const std::string hash = file_hash(network_path);
  if (hash != scene.network_hash)
    throw Error(network_path + ": network differs from the one scene " + std::to_string(scene.id) +
                " was recorded with (" + scene.network_path + ", hash " + scene.network_hash +
                "; this file hashes to " + hash + ")");
}

const std::string& LogReader::path() const { return impl_->c->path; }
std::string LogReader::bevsim_version() const { return impl_->bevsim_version; }
std::string LogReader::meta(const std::string& key) const {
  const auto all = read_meta(*impl_->c);
  const auto it = all.find(key);
  return it == all.end() ? std::string() : it->second;
}
std::string LogReader::created_at() const { return impl_->created_at; }

}  // namespace bevsim
