// LogWriter: appends runs, frames and scenes to a log, one transaction per run.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <unordered_map>
#include <utility>

#include "sim/log/log.hpp"
#include "sim/log/sqlite.hpp"
#include "sim/world/error.hpp"

namespace bevsim {
namespace {

using namespace log_detail;

// Rows go in with multi-row INSERTs of up to this many rows: running the statement once per row
// was a large share of the recording cost.
constexpr int kRowsPerInsert = 32;

// "<head> VALUES (?1,?2,..,?(1+columns)),(?1,...),...": `rows` tuples of the shared ?1 (the frame
// id) followed by `columns` parameters each, numbered consecutively from ?2.
std::string multi_insert_sql(const char* head, int columns, int rows) {
  std::string sql = std::string(head) + " VALUES ";
  int p = 2;
  for (int r = 0; r < rows; ++r) {
    sql += r ? ",(?1" : "(?1";
    for (int k = 0; k < columns; ++k) sql += ",?" + std::to_string(p++);
    sql += ')';
  }
  return sql;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string frame_label(std::int64_t index, double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "frame %lld (t=%.3f s)", static_cast<long long>(index), t);
  return buf;
}

void check_actor(const std::string& where, const Actor& a) {
  if (a.id.empty()) throw Error(where + ": an actor has an empty id");
  const struct {
    const char* name;
    double value;
  } fields[] = {{"x", a.pose.x},    {"y", a.pose.y},      {"yaw", a.pose.yaw}, {"speed", a.speed},
                {"accel", a.accel}, {"length", a.length}, {"width", a.width}};
  for (const auto& f : fields)
    if (!std::isfinite(f.value))
      throw Error(where + ": actor '" + a.id + "': " + f.name + " is not finite");
  if (static_cast<unsigned>(a.kind) > static_cast<unsigned>(ActorKind::cyclist))
    throw Error(where + ": actor '" + a.id + "': invalid kind " +
                std::to_string(static_cast<unsigned>(a.kind)));
}

}  // namespace

void RunInfo::validate() const {
  if (scenario.empty()) throw Error("RunInfo.scenario: empty");
  if (network_path.empty()) throw Error("RunInfo.network_path: empty");
  if (network_hash.empty()) throw Error("RunInfo.network_hash: empty");
  if (!std::isfinite(dt) || dt <= 0.0) throw Error("RunInfo.dt: must be finite and > 0 s");
  if (seed < 0) throw Error("RunInfo.seed: must be >= 0 (a SUMO seed)");
}

// ---------------------------------------------------------------------------------------------
// LogWriter

struct LogWriter::Impl {
  std::unique_ptr<Connection> c;  // declared first: the statements below finalize before it closes
  Stmt ins_run, upd_run, max_frame, ins_frame, ins_scene, ins_route;
  // ins_actors[k] / ins_signals[k] insert k rows at once, prepared on first use.
  std::vector<Stmt> ins_actors, ins_signals;

  bool in_run = false;
  RunInfo run;
  std::int64_t run_id = 0;
  std::int64_t first_frame_id = 0;
  std::vector<double> frame_t;  // s, t of each frame of the open run
  // For each actor of the open run, the frame-index intervals [a, b] in which it appears, so
  // add_scene can check its ego without a query.
  std::unordered_map<std::string, std::vector<std::pair<std::int64_t, std::int64_t>>> presence;
  // The frame ranges of the run's scenes, by ego: two of one ego may not overlap (the readers
  // refuse that, as it counts frames twice).
  std::unordered_map<std::string, std::vector<std::pair<std::int64_t, std::int64_t>>> scenes_of_ego;
  std::vector<const Actor*> actors;  // scratch, reused between frames
  std::vector<const SignalState*> signals;

  void require_run(const char* call) const {
    if (!in_run) throw Error(c->path + ": " + call + ": no run is open (call begin_run first)");
  }
  void reset_run() {
    in_run = false;
    frame_t.clear();
    presence.clear();
    scenes_of_ego.clear();
  }
  // A SQLite failure in the middle of a run leaves it half written: roll the whole run back.
  [[noreturn]] void fail_run(const std::string& what) {
    const std::string msg = c->path + ": " + what + ": " + sqlite3_errmsg(c->db);
    sqlite3_exec(c->db, "ROLLBACK", nullptr, nullptr, nullptr);
    reset_run();
    throw Error(msg + " (the run was rolled back)");
  }
  const Stmt& actor_insert(int rows) {
    if (ins_actors.empty()) ins_actors.resize(kRowsPerInsert + 1);
    if (!ins_actors[rows].get())
      ins_actors[rows] = Stmt(*c, multi_insert_sql("INSERT INTO actor_state(frame_id, actor_id, "
                                                   "kind, x, y, yaw, speed, accel, length, width)",
                                                   9, rows)
                                      .c_str());
    return ins_actors[rows];
  }
  const Stmt& signal_insert(int rows) {
    if (ins_signals.empty()) ins_signals.resize(kRowsPerInsert + 1);
    if (!ins_signals[rows].get())
      ins_signals[rows] = Stmt(
          *c,
          multi_insert_sql("INSERT INTO signal_state(frame_id, lane_id, state)", 2, rows).c_str());
    return ins_signals[rows];
  }
  void step(const Stmt& s, const char* what) {
    const int rc = sqlite3_step(s.get());
    sqlite3_reset(s.get());
    if (rc != SQLITE_DONE) fail_run(what);
  }
};

LogWriter::LogWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
LogWriter::LogWriter(LogWriter&&) noexcept = default;
LogWriter& LogWriter::operator=(LogWriter&& o) noexcept {
  if (this != &o) {
    if (impl_ && impl_->in_run) abort_run();
    impl_ = std::move(o.impl_);
  }
  return *this;
}
LogWriter::~LogWriter() {
  if (!impl_) return;
  if (impl_->in_run) sqlite3_exec(impl_->c->db, "ROLLBACK", nullptr, nullptr, nullptr);
  // Out of WAL mode once written: a WAL log makes every later reader create -wal and -shm files
  // beside it (SQLite needs them to read one), even a read-only command such as `logs info`. The
  // switch checkpoints the WAL into the file; it fails, keeping WAL, while another connection has
  // the log open, and the next writer switches WAL on again.
  sqlite3_exec(impl_->c->db, "PRAGMA journal_mode=DELETE", nullptr, nullptr, nullptr);
}

LogWriter LogWriter::open(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool created = !fs::exists(path, ec);
  try {
    return open_log(path);
  } catch (const Error&) {
    // A log that could not be made (a full disk) leaves no empty SQLite file behind.
    if (created) {
      for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(path + suffix, ec);
    }
    throw;
  }
}

LogWriter LogWriter::open_log(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(path, ec)) {
    check_sqlite_header(path);
  } else if (fs::path(path).has_parent_path()) {
    fs::create_directories(fs::path(path).parent_path(), ec);
  }
  auto impl = std::make_unique<Impl>();
  impl->c = open_connection(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  Connection& c = *impl->c;

  // Any query fails on a file that is not a database; this one also tells a new file apart.
  sqlite3_stmt* raw = nullptr;
  std::int64_t objects = -1;
  if (sqlite3_prepare_v2(c.db, "SELECT count(*) FROM sqlite_master", -1, &raw, nullptr) ==
          SQLITE_OK &&
      sqlite3_step(raw) == SQLITE_ROW)
    objects = sqlite3_column_int64(raw, 0);
  sqlite3_finalize(raw);
  if (objects < 0) fail_not_a_log(c);

  if (objects > 0) read_meta(c);  // refuse a foreign database before changing anything in it
  {
    // The pragma answers with the mode in force, which stays the old one where WAL is impossible.
    Stmt wal(c, "PRAGMA journal_mode=WAL");
    if (sqlite3_step(wal.get()) != SQLITE_ROW) c.fail("cannot switch to WAL");
    const std::string mode = column_text(wal.get(), 0);
    if (mode != "wal")
      throw Error(path + ": cannot switch to WAL (journal mode stays " + mode + ")");
  }
  c.exec("PRAGMA synchronous=NORMAL", "cannot set synchronous");
  // The default page cache (2 MB) is kept on purpose: a long run's transaction spills to the WAL
  // as it goes (uncommitted, so invisible), and a larger cache measured slower, as its pages are
  // fresh allocations that the kernel has to zero.
  if (objects == 0) {
    // Another writer may be creating the same file: the IF NOT EXISTS / OR IGNORE forms make the
    // second one a no-op, and BEGIN IMMEDIATE serializes them.
    c.exec("BEGIN IMMEDIATE", "cannot start a transaction");
    c.exec(kLogSchema, "cannot create the log tables");
    Stmt meta(c, "INSERT OR IGNORE INTO meta(key, value) VALUES (?1, ?2)");
    const std::pair<std::string, std::string> rows[] = {
        {"format_version", std::to_string(kLogFormatVersion)},
        {"bevsim_version", BEVSIM_VERSION},
        {"created_at", utc_now()}};
    for (const auto& [key, value] : rows) {
      meta.text(1, key);
      meta.text(2, value);
      meta.run(c, "cannot write meta");
    }
    c.exec("COMMIT", "cannot create the log");
    read_meta(c);
  } else {
    // A log from before the optional tables (scene_route) gets them; every statement of the
    // schema is IF NOT EXISTS, so nothing else changes.
    c.exec(kLogSchema, "cannot add the newer log tables");
  }

  impl->ins_run = Stmt(c,
                       "INSERT INTO run(scenario, seed, network_path, network_hash, dt, "
                       "first_frame_id, frame_count, created_at) VALUES (?1,?2,?3,?4,?5,?6,0,?7)");
  impl->upd_run = Stmt(c, "UPDATE run SET frame_count = ?1 WHERE id = ?2");
  impl->max_frame = Stmt(c, "SELECT coalesce(max(id), 0) FROM frame");
  impl->ins_frame = Stmt(c, "INSERT INTO frame(id, run_id, idx, t) VALUES (?1, ?2, ?3, ?4)");
  impl->ins_scene = Stmt(c,
                         "INSERT INTO scene(run_id, ego_id, first_frame, last_frame, "
                         "frame_count, duration) VALUES (?1,?2,?3,?4,?5,?6)");
  impl->ins_route = Stmt(c, "INSERT INTO scene_route(scene_id, edges) VALUES (?1, ?2)");
  return LogWriter(std::move(impl));
}

void LogWriter::begin_run(const RunInfo& run) {
  Impl& w = *impl_;
  if (w.in_run) throw Error(w.c->path + ": begin_run: a run is already open");
  try {
    run.validate();
  } catch (const Error& e) {
    throw Error(w.c->path + ": begin_run: " + e.what());
  }
  // IMMEDIATE takes the write lock now, so the frame ids picked below stay ours.
  w.c->exec("BEGIN IMMEDIATE", "begin_run: cannot start a transaction");
  w.in_run = true;
  w.run = run;
  if (sqlite3_step(w.max_frame.get()) != SQLITE_ROW) {
    sqlite3_reset(w.max_frame.get());
    w.fail_run("begin_run: cannot read frame ids");
  }
  w.first_frame_id = sqlite3_column_int64(w.max_frame.get(), 0) + 1;
  sqlite3_reset(w.max_frame.get());

  const std::string created_at = utc_now();
  w.ins_run.text(1, w.run.scenario);
  w.ins_run.integer(2, w.run.seed);
  w.ins_run.text(3, w.run.network_path);
  w.ins_run.text(4, w.run.network_hash);
  w.ins_run.real(5, w.run.dt);
  w.ins_run.integer(6, w.first_frame_id);
  w.ins_run.text(7, created_at);
  w.step(w.ins_run, "begin_run: cannot write the run");
  w.run_id = sqlite3_last_insert_rowid(w.c->db);
}

std::int64_t LogWriter::add_frame(const Frame& frame) {
  Impl& w = *impl_;
  w.require_run("add_frame");
  const auto index = static_cast<std::int64_t>(w.frame_t.size());
  const std::string where = w.c->path + ": add_frame: " + frame_label(index, frame.t);
  if (!std::isfinite(frame.t)) throw Error(where + ": t is not finite");
  if (!w.frame_t.empty() && !(frame.t > w.frame_t.back()))
    throw Error(where + ": t is not after the previous frame's t");

  // Validate everything before the first insert, so that a refused frame stores nothing.
  w.actors.clear();
  if (!frame.ego.id.empty()) w.actors.push_back(&frame.ego);
  for (const Actor& a : frame.actors) w.actors.push_back(&a);
  for (const Actor* a : w.actors) check_actor(where, *a);
  // Inserting in primary-key order appends to the B-tree instead of splitting pages.
  std::sort(w.actors.begin(), w.actors.end(),
            [](const Actor* a, const Actor* b) { return a->id < b->id; });
  for (std::size_t i = 1; i < w.actors.size(); ++i)
    if (w.actors[i]->id == w.actors[i - 1]->id)
      throw Error(where + ": duplicate actor id '" + w.actors[i]->id + "'");
  w.signals.clear();
  for (const SignalState& s : frame.signals) {
    if (s.lane_id.empty()) throw Error(where + ": a signal has an empty lane id");
    if (static_cast<unsigned>(s.color) > static_cast<unsigned>(SignalColor::green))
      throw Error(where + ": signal of lane '" + s.lane_id + "': invalid color");
    w.signals.push_back(&s);
  }
  std::sort(w.signals.begin(), w.signals.end(),
            [](const SignalState* a, const SignalState* b) { return a->lane_id < b->lane_id; });
  for (std::size_t i = 1; i < w.signals.size(); ++i)
    if (w.signals[i]->lane_id == w.signals[i - 1]->lane_id)
      throw Error(where + ": duplicate signal lane '" + w.signals[i]->lane_id + "'");

  const std::int64_t frame_id = w.first_frame_id + index;
  w.ins_frame.integer(1, frame_id);
  w.ins_frame.integer(2, w.run_id);
  w.ins_frame.integer(3, index);
  w.ins_frame.real(4, frame.t);
  w.step(w.ins_frame, "add_frame: cannot write the frame");

  for (std::size_t i = 0; i < w.actors.size(); i += kRowsPerInsert) {
    const int rows = static_cast<int>(std::min<std::size_t>(kRowsPerInsert, w.actors.size() - i));
    const Stmt& ins = w.actor_insert(rows);
    ins.integer(1, frame_id);
    for (int r = 0; r < rows; ++r) {
      const Actor& a = *w.actors[i + r];
      const int p = 2 + 9 * r;
      ins.text(p, a.id);
      ins.integer(p + 1, static_cast<std::int64_t>(a.kind));
      ins.real(p + 2, a.pose.x);
      ins.real(p + 3, a.pose.y);
      ins.real(p + 4, a.pose.yaw);
      ins.real(p + 5, a.speed);
      ins.real(p + 6, a.accel);
      ins.real(p + 7, a.length);
      ins.real(p + 8, a.width);
    }
    w.step(ins, "add_frame: cannot write the actor states");
  }
  for (std::size_t i = 0; i < w.signals.size(); i += kRowsPerInsert) {
    const int rows = static_cast<int>(std::min<std::size_t>(kRowsPerInsert, w.signals.size() - i));
    const Stmt& ins = w.signal_insert(rows);
    ins.integer(1, frame_id);
    for (int r = 0; r < rows; ++r) {
      const SignalState& sig = *w.signals[i + r];
      ins.text(2 + 2 * r, sig.lane_id);
      ins.integer(3 + 2 * r, static_cast<std::int64_t>(sig.color));
    }
    w.step(ins, "add_frame: cannot write the signal states");
  }

  w.frame_t.push_back(frame.t);
  for (const Actor* a : w.actors) {
    auto& intervals = w.presence[a->id];
    if (!intervals.empty() && intervals.back().second == index - 1)
      intervals.back().second = index;
    else
      intervals.emplace_back(index, index);
  }
  return index;
}

std::int64_t LogWriter::add_scene(const SceneInfo& scene) {
  Impl& w = *impl_;
  w.require_run("add_scene");
  const std::string where = w.c->path + ": add_scene(ego '" + scene.ego_id + "')";
  if (scene.ego_id.empty()) throw Error(where + ": ego_id is empty");
  for (const std::string& edge : scene.route)
    if (edge.empty() || edge.find_first_of(" \t\r\n") != std::string::npos)
      throw Error(where + ": route edge `" + edge + "` is empty or holds whitespace");
  const auto n = static_cast<std::int64_t>(w.frame_t.size());
  if (scene.first_frame < 0 || scene.first_frame > scene.last_frame || scene.last_frame >= n)
    throw Error(where + ": frame range [" + std::to_string(scene.first_frame) + ", " +
                std::to_string(scene.last_frame) + "] is not inside the run's " +
                std::to_string(n) + " frames");
  const auto it = w.presence.find(scene.ego_id);
  bool covered = false;
  if (it != w.presence.end())
    for (const auto& [a, b] : it->second)
      if (a <= scene.first_frame && scene.last_frame <= b) covered = true;
  if (!covered)
    throw Error(where + ": the ego is missing from some frame of [" +
                std::to_string(scene.first_frame) + ", " + std::to_string(scene.last_frame) + "]");

  auto& taken = w.scenes_of_ego[scene.ego_id];
  for (const auto& [a, b] : taken)
    if (scene.first_frame <= b && a <= scene.last_frame)
      throw Error(where + ": frames [" + std::to_string(scene.first_frame) + ", " + std::to_string(scene.last_frame) +
                  "] overlap the ego's scene over [" + std::to_string(a) + ", " + std::to_string(b) + "]");
  taken.emplace_back(scene.first_frame, scene.last_frame);

  const Stmt& s = w.ins_scene;
  s.integer(1, w.run_id);
  s.text(2, scene.ego_id);
  s.integer(3, scene.first_frame);
  s.integer(4, scene.last_frame);
  s.integer(5, scene.last_frame - scene.first_frame + 1);
  s.real(6, w.frame_t[scene.last_frame] - w.frame_t[scene.first_frame]);
  w.step(s, "add_scene: cannot write the scene");
  const std::int64_t id = sqlite3_last_insert_rowid(w.c->db);
  if (!scene.route.empty()) {
    const Stmt& r = w.ins_route;
    const std::string edges = join_route_edges(scene.route);  // bound without a copy: lives until the step
    r.integer(1, id);
    r.text(2, edges);
    w.step(r, "add_scene: cannot write the scene's route");
  }
  return id;
}

void LogWriter::commit_run() {
  Impl& w = *impl_;
  w.require_run("commit_run");
  w.upd_run.integer(1, static_cast<std::int64_t>(w.frame_t.size()));
  w.upd_run.integer(2, w.run_id);
  w.step(w.upd_run, "commit_run: cannot update the run");
  if (sqlite3_exec(w.c->db, "COMMIT", nullptr, nullptr, nullptr) != SQLITE_OK)
    w.fail_run("commit_run: cannot commit");
  w.reset_run();
}

void LogWriter::abort_run() {
  Impl& w = *impl_;
  if (!w.in_run) return;
  sqlite3_exec(w.c->db, "ROLLBACK", nullptr, nullptr, nullptr);
  w.reset_run();
}

void LogWriter::append_log(const std::string& other_path) {
  Impl& w = *impl_;
  if (w.in_run) throw Error(w.c->path + ": append_log: a run is open");
  LogReader::open(other_path);  // refuses a missing, corrupt or foreign file, naming it
  sqlite3* db = w.c->db;
  auto exec = [&](const std::string& sql, const char* what) {
    char* message = nullptr;
    if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
      const std::string why = message ? message : "unknown error";
      sqlite3_free(message);
      sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
      sqlite3_exec(db, "DETACH DATABASE part", nullptr, nullptr, nullptr);
      throw Error(w.c->path + ": append_log(" + other_path + "): " + what + ": " + why);
    }
  };
  auto max_id = [&](const char* table) {
    sqlite3_stmt* stmt = nullptr;
    const std::string sql = std::string("SELECT COALESCE(MAX(id), 0) FROM main.") + table;
    std::int64_t value = 0;
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr) == SQLITE_OK && sqlite3_step(stmt) == SQLITE_ROW)
      value = sqlite3_column_int64(stmt, 0);
    sqlite3_finalize(stmt);
    return std::to_string(value);
  };
  std::string quoted = "'";
  for (char ch : other_path) quoted += ch == '\'' ? std::string("''") : std::string(1, ch);
  quoted += "'";
  exec("ATTACH DATABASE " + quoted + " AS part", "cannot attach");
  exec("BEGIN IMMEDIATE", "cannot begin");
  const std::string run_off = max_id("run"), frame_off = max_id("frame"), scene_off = max_id("scene");
  exec("INSERT INTO main.run SELECT id + " + run_off + ", scenario, seed, network_path, network_hash, dt, "
       "first_frame_id + " + frame_off + ", frame_count, created_at FROM part.run ORDER BY id",
       "cannot copy runs");
  exec("INSERT INTO main.frame SELECT id + " + frame_off + ", run_id + " + run_off + ", idx, t FROM part.frame ORDER BY id",
       "cannot copy frames");
  exec("INSERT INTO main.actor_state SELECT frame_id + " + frame_off +
       ", actor_id, kind, x, y, yaw, speed, accel, length, width FROM part.actor_state",
       "cannot copy actor states");
  exec("INSERT INTO main.signal_state SELECT frame_id + " + frame_off + ", lane_id, state FROM part.signal_state",
       "cannot copy signal states");
  exec("INSERT INTO main.scene SELECT id + " + scene_off + ", run_id + " + run_off +
       ", ego_id, first_frame, last_frame, frame_count, duration FROM part.scene ORDER BY id",
       "cannot copy scenes");
  // Parts written before routes were stored have no scene_route table.
  bool part_has_routes = false;
  {
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v2(db, "SELECT count(*) FROM part.sqlite_master WHERE type = 'table' AND name = 'scene_route'",
                           -1, &stmt, nullptr) == SQLITE_OK &&
        sqlite3_step(stmt) == SQLITE_ROW)
      part_has_routes = sqlite3_column_int64(stmt, 0) > 0;
    sqlite3_finalize(stmt);
  }
  if (part_has_routes)
    exec("INSERT INTO main.scene_route SELECT scene_id + " + scene_off + ", edges FROM part.scene_route ORDER BY scene_id",
         "cannot copy scene routes");
  exec("COMMIT", "cannot commit");
  exec("DETACH DATABASE part", "cannot detach");
}

void LogWriter::set_meta(const std::string& key, const std::string& value) {
  if (impl_->in_run) throw Error(impl_->c->path + ": set_meta: a run is open");
  if (key == "format_version" || key == "bevsim_version" || key == "created_at")
    throw Error(impl_->c->path + ": set_meta: `" + key + "` is the log's own key");
  Stmt set(*impl_->c, "INSERT OR REPLACE INTO meta(key, value) VALUES (?1, ?2)");
  set.text(1, key);
  set.text(2, value);
  set.run(*impl_->c, "cannot write meta");
}

bool LogWriter::in_run() const { return impl_->in_run; }
const std::string& LogWriter::path() const { return impl_->c->path; }

}  // namespace bevsim
