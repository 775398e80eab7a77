// The log's schema (format version kLogFormatVersion, described in sim/log/log.hpp) and the
// checks shared by the writer and the reader: file header, connection set-up, meta table.
#include <cerrno>
#include <cstring>
#include <fstream>

#include "sim/log/log.hpp"
#include "sim/log/sqlite.hpp"

namespace bevsim::log_detail {

// The per-frame doubles (t, x, y, ...) are declared without a type on purpose. A column
// declared REAL has REAL affinity, and SQLite then stores whole-valued doubles as integers to
// save space, which turns -0.0 into +0.0 on the way back. Without affinity every value is kept
// exactly as bound: an 8-byte IEEE REAL (typeof() = 'real'), bit for bit.
const char* const kLogSchema = R"sql(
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

std::string column_text(sqlite3_stmt* s, int i) {
  // sqlite3_column_text returns NULL for an SQL NULL; a std::string from nullptr is UB.
  const unsigned char* p = sqlite3_column_text(s, i);
  return p ? std::string(reinterpret_cast<const char*>(p),
                         static_cast<std::size_t>(sqlite3_column_bytes(s, i)))
           : std::string();
}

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

}  // namespace bevsim::log_detail
