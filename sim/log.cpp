#include "sim/log.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <unordered_map>
#include <utility>

#include "sim/error.hpp"
#include "sim/io.hpp"

namespace bevsim {
namespace {

// The per-frame doubles (t, x, y, ...) are declared without a type on purpose. A column
// declared REAL has REAL affinity, and SQLite then stores whole-valued doubles as integers to
// save space, which turns -0.0 into +0.0 on the way back. Without affinity every value is kept
// exactly as bound: an 8-byte IEEE REAL (typeof() = 'real'), bit for bit.
constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS run(
  id INTEGER PRIMARY KEY,
  scenario TEXT NOT NULL,
  seed INTEGER NOT NULL,
  network_path TEXT NOT NULL,
  network_hash TEXT NOT NULL,
  dt NOT NULL,
  first_frame_id INTEGER NOT NULL,
  frame_count INTEGER NOT NULL,
  created_at TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS frame(
  id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL REFERENCES run(id),
  idx INTEGER NOT NULL,
  t NOT NULL);
CREATE UNIQUE INDEX IF NOT EXISTS frame_by_run ON frame(run_id, idx);
CREATE TABLE IF NOT EXISTS actor_state(
  frame_id INTEGER NOT NULL,
  actor_id TEXT NOT NULL,
  kind INTEGER NOT NULL,
  x NOT NULL, y NOT NULL, yaw NOT NULL, speed NOT NULL, accel NOT NULL,
  length NOT NULL, width NOT NULL,
  PRIMARY KEY(frame_id, actor_id)) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS signal_state(
  frame_id INTEGER NOT NULL,
  lane_id TEXT NOT NULL,
  state INTEGER NOT NULL,
  PRIMARY KEY(frame_id, lane_id)) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS scene(
  id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL REFERENCES run(id),
  ego_id TEXT NOT NULL,
  first_frame INTEGER NOT NULL,
  last_frame INTEGER NOT NULL,
  frame_count INTEGER NOT NULL,
  duration NOT NULL);
CREATE INDEX IF NOT EXISTS scene_by_run ON scene(run_id);
CREATE INDEX IF NOT EXISTS scene_by_ego ON scene(ego_id);
)sql";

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

// A second writer waits this long for the first one's run to commit.
constexpr int kBusyTimeoutMs = 60000;

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// One open database handle and the path it came from, for messages.
struct Connection {
  std::string path;
  sqlite3* db = nullptr;

  Connection() = default;
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;
  ~Connection() {
    if (db) sqlite3_close_v2(db);
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(path + ": " + what + ": " + (db ? sqlite3_errmsg(db) : "out of memory"));
  }
  void exec(const char* sql, const char* what) const {
    if (sqlite3_exec(db, sql, nullptr, nullptr, nullptr) != SQLITE_OK) fail(what);
  }
};

// An owned prepared statement.
class Stmt {
 public:
  Stmt() = default;
  Stmt(const Connection& c, const char* sql) {
    if (sqlite3_prepare_v3(c.db, sql, -1, SQLITE_PREPARE_PERSISTENT, &s_, nullptr) != SQLITE_OK)
      c.fail(std::string("not a bevsim log (cannot prepare \"") + sql + "\")");
  }
  Stmt(Stmt&& o) noexcept : s_(std::exchange(o.s_, nullptr)) {}
  Stmt& operator=(Stmt&& o) noexcept {
    if (this != &o) {
      sqlite3_finalize(s_);
      s_ = std::exchange(o.s_, nullptr);
    }
    return *this;
  }
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;
  ~Stmt() { sqlite3_finalize(s_); }

  sqlite3_stmt* get() const { return s_; }
  // Binds text that outlives the next step() (no copy).
  void text(int i, const std::string& s) const {
    sqlite3_bind_text(s_, i, s.data(), static_cast<int>(s.size()), SQLITE_STATIC);
  }
  void real(int i, double v) const { sqlite3_bind_double(s_, i, v); }
  void integer(int i, std::int64_t v) const { sqlite3_bind_int64(s_, i, v); }
  // Runs a statement that returns no rows, then resets it for reuse.
  void run(const Connection& c, const char* what) const {
    const int rc = sqlite3_step(s_);
    sqlite3_reset(s_);
    if (rc != SQLITE_DONE) c.fail(what);
  }

 private:
  sqlite3_stmt* s_ = nullptr;
};

std::string column_text(sqlite3_stmt* s, int i) {
  // sqlite3_column_text returns NULL for an SQL NULL; a std::string from nullptr is UB.
  const unsigned char* p = sqlite3_column_text(s, i);
  return p ? std::string(reinterpret_cast<const char*>(p),
                         static_cast<std::size_t>(sqlite3_column_bytes(s, i)))
           : std::string();
}

// SQLite, given a short file of garbage, may take it for an empty database and write over it.
// Checking the 16-byte header first refuses such a file before SQLite touches it.
void check_sqlite_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open log: " + std::strerror(errno));
  char header[16] = {};
  in.read(header, sizeof header);
  const std::streamsize n = in.gcount();
  if (n == 0) return;  // an empty file is an empty database
  if (n < 16 || std::memcmp(header, "SQLite format 3", 16) != 0)
    throw Error(path + ": not a bevsim log: not a SQLite database (bad file header)");
}

std::unique_ptr<Connection> open_connection(const std::string& path, int flags) {
  auto c = std::make_unique<Connection>();
  c->path = path;
  // NOMUTEX: a connection is used by one thread at a time (see log.hpp), and the per-call
  // locking of the default serialized mode was a fifth of the cost of reading a frame.
  const int rc = sqlite3_open_v2(path.c_str(), &c->db, flags | SQLITE_OPEN_NOMUTEX, nullptr);
  if (rc != SQLITE_OK) c->fail("cannot open log");
  sqlite3_extended_result_codes(c->db, 1);
  sqlite3_busy_timeout(c->db, kBusyTimeoutMs);
  return c;
}

[[noreturn]] void fail_not_a_log(const Connection& c) {
  const int code = sqlite3_errcode(c.db) & 0xff;
  const std::string msg = sqlite3_errmsg(c.db);
  if (code == SQLITE_NOTADB || code == SQLITE_CORRUPT)
    throw Error(c.path + ": not a bevsim log: corrupt or not a SQLite database (" + msg + ")");
  throw Error(c.path + ": not a bevsim log (" + msg + ")");
}

// Reads the meta table and refuses a file that is not a bevsim log of this format version.
std::unordered_map<std::string, std::string> read_meta(const Connection& c) {
  sqlite3_stmt* raw = nullptr;
  if (sqlite3_prepare_v2(c.db, "SELECT key, value FROM meta", -1, &raw, nullptr) != SQLITE_OK) {
    sqlite3_finalize(raw);
    fail_not_a_log(c);
  }
  std::unordered_map<std::string, std::string> meta;
  int rc;
  while ((rc = sqlite3_step(raw)) == SQLITE_ROW) meta[column_text(raw, 0)] = column_text(raw, 1);
  sqlite3_finalize(raw);
  if (rc != SQLITE_DONE) fail_not_a_log(c);
  const auto it = meta.find("format_version");
  if (it == meta.end()) throw Error(c.path + ": not a bevsim log: meta has no format_version");
  const std::string want = std::to_string(kLogFormatVersion);
  if (it->second != want)
    throw Error(c.path + ": log format version " + it->second +
                " is not supported (this build reads version " + want + ")");
  return meta;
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
}

// ---------------------------------------------------------------------------------------------
// LogWriter

struct LogWriter::Impl {
  std::unique_ptr<Connection> c;  // declared first: the statements below finalize before it closes
  Stmt ins_run, upd_run, max_frame, ins_frame, ins_scene;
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
  std::vector<const Actor*> actors;  // scratch, reused between frames
  std::vector<const SignalState*> signals;

  void require_run(const char* call) const {
    if (!in_run) throw Error(c->path + ": " + call + ": no run is open (call begin_run first)");
  }
  void reset_run() {
    in_run = false;
    frame_t.clear();
    presence.clear();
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
  if (impl_ && impl_->in_run) sqlite3_exec(impl_->c->db, "ROLLBACK", nullptr, nullptr, nullptr);
}

LogWriter LogWriter::open(const std::string& path) {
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
    c.exec(kSchema, "cannot create the log tables");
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

  const Stmt& s = w.ins_scene;
  s.integer(1, w.run_id);
  s.text(2, scene.ego_id);
  s.integer(3, scene.first_frame);
  s.integer(4, scene.last_frame);
  s.integer(5, scene.last_frame - scene.first_frame + 1);
  s.real(6, w.frame_t[scene.last_frame] - w.frame_t[scene.first_frame]);
  w.step(s, "add_scene: cannot write the scene");
  return sqlite3_last_insert_rowid(w.c->db);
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
  exec("COMMIT", "cannot commit");
  exec("DETACH DATABASE part", "cannot detach");
}

bool LogWriter::in_run() const { return impl_->in_run; }
const std::string& LogWriter::path() const { return impl_->c->path; }

// ---------------------------------------------------------------------------------------------
// LogReader and FrameCursor

struct LogReader::Impl {
  std::shared_ptr<Connection> c;
  std::string bevsim_version;
  std::string created_at;
};

namespace {

constexpr const char* kSceneQuery =
    "SELECT s.id, s.run_id, r.scenario, r.seed, r.network_path, r.network_hash, r.dt, "
    "s.duration, s.frame_count, s.ego_id, s.first_frame, s.last_frame, r.first_frame_id "
    "FROM scene s JOIN run r ON r.id = s.run_id";

// Fills `m` from a row of kSceneQuery and returns the scene's first frame id.
std::int64_t scene_from_row(sqlite3_stmt* s, SceneMeta& m) {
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
  out.t = sqlite3_column_double(k.frames.get(), 1) - k.t0;

  // The actor and signal queries run over the whole range in primary-key order; each call
  // consumes the rows of one frame id. Elements of `out` are overwritten in place so that their
  // strings keep their capacity from frame to frame.
  bool have_ego = false;
  std::size_t n_actors = 0;
  sqlite3_stmt* a = k.actors.get();
  while (k.actor_rc == SQLITE_ROW) {
    const std::int64_t fid = sqlite3_column_int64(a, 0);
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
    dst->pose.x = sqlite3_column_double(a, 3);
    dst->pose.y = sqlite3_column_double(a, 4);
    dst->pose.yaw = sqlite3_column_double(a, 5);
    dst->speed = sqlite3_column_double(a, 6);
    dst->accel = sqlite3_column_double(a, 7);
    dst->length = sqlite3_column_double(a, 8);
    dst->width = sqlite3_column_double(a, 9);
    k.actor_rc = k.step(k.actors);
  }
  out.actors.resize(n_actors);
  if (!have_ego) k.corrupt("ego '" + k.ego_id + "' is missing from frame id " + std::to_string(id));

  std::size_t n_signals = 0;
  sqlite3_stmt* s = k.signals.get();
  while (k.signal_rc == SQLITE_ROW) {
    const std::int64_t fid = sqlite3_column_int64(s, 0);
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
  if (!fs::exists(path, ec)) throw Error(path + ": cannot open log: no such file");
  if (!fs::is_regular_file(path, ec)) throw Error(path + ": cannot open log: not a regular file");
  check_sqlite_header(path);
  auto impl = std::make_shared<Impl>();
  impl->c = open_connection(path, SQLITE_OPEN_READONLY);
  const auto meta = read_meta(*impl->c);
  const auto get = [&](const char* key) {
    const auto it = meta.find(key);
    return it == meta.end() ? std::string() : it->second;
  };
  impl->bevsim_version = get("bevsim_version");
  impl->created_at = get("created_at");
  // Preparing the queries checks that every table and column is there.
  Stmt(*impl->c, kSceneQuery);
  Stmt(*impl->c, "SELECT id, t FROM frame");
  Stmt(*impl->c,
       "SELECT frame_id, actor_id, kind, x, y, yaw, speed, accel, length, width "
       "FROM actor_state");
  Stmt(*impl->c, "SELECT frame_id, lane_id, state FROM signal_state");
  return LogReader(std::move(impl));
}

std::vector<SceneMeta> LogReader::scenes() const {
  const Connection& c = *impl_->c;
  Stmt q(c, (std::string(kSceneQuery) + " ORDER BY s.id").c_str());
  std::vector<SceneMeta> out;
  int rc;
  while ((rc = sqlite3_step(q.get())) == SQLITE_ROW) {
    out.emplace_back();
    scene_from_row(q.get(), out.back());
  }
  if (rc != SQLITE_DONE) c.fail("cannot list scenes");
  return out;
}

SceneMeta LogReader::scene(std::int64_t scene_id) const {
  const Connection& c = *impl_->c;
  Stmt q(c, (std::string(kSceneQuery) + " WHERE s.id = ?1").c_str());
  q.integer(1, scene_id);
  SceneMeta m;
  const int rc = sqlite3_step(q.get());
  if (rc == SQLITE_DONE) throw Error(c.path + ": no scene with id " + std::to_string(scene_id));
  if (rc != SQLITE_ROW) c.fail("cannot read scene " + std::to_string(scene_id));
  scene_from_row(q.get(), m);
  return m;
}

FrameCursor LogReader::frames(std::int64_t scene_id, std::int64_t offset,
                              std::int64_t count) const {
  const Connection& c = *impl_->c;
  SceneMeta m;
  std::int64_t first_id;
  {
    Stmt q(c, (std::string(kSceneQuery) + " WHERE s.id = ?1").c_str());
    q.integer(1, scene_id);
    const int rc = sqlite3_step(q.get());
    if (rc == SQLITE_DONE) throw Error(c.path + ": no scene with id " + std::to_string(scene_id));
    if (rc != SQLITE_ROW) c.fail("cannot read scene " + std::to_string(scene_id));
    first_id = scene_from_row(q.get(), m);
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
    k->t0 = sqlite3_column_double(t0.get(), 0);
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
  const std::string hash = file_hash(network_path);
  if (hash != scene.network_hash)
    throw Error(network_path + ": network differs from the one scene " + std::to_string(scene.id) +
                " was recorded with (" + scene.network_path + ", hash " + scene.network_hash +
                "; this file hashes to " + hash + ")");
}

const std::string& LogReader::path() const { return impl_->c->path; }
std::string LogReader::bevsim_version() const { return impl_->bevsim_version; }
std::string LogReader::created_at() const { return impl_->created_at; }

}  // namespace bevsim
