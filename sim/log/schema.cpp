// The log's schema (format version kLogFormatVersion, described in sim/log/log.hpp) and the
// checks shared by the writer and the reader: file header, connection set-up, meta table.
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "sim/log/log.hpp"
#include "sim/log/sqlite.hpp"

namespace bevsim {

std::vector<std::string> split_route_edges(const std::string& edges) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (at < edges.size()) {
    const std::size_t end = std::min(edges.find(' ', at), edges.size());
    out.push_back(edges.substr(at, end - at));
    at = end + 1;
  }
  return out;
}

std::string join_route_edges(const std::vector<std::string>& edges) {
  std::string out;
  for (const std::string& e : edges) out += (out.empty() ? "" : " ") + e;
  return out;
}

}  // namespace bevsim

namespace bevsim::log_detail {

// Every table is STRICT (SQLite 3.37+), so a value of the wrong type (TEXT in an INTEGER
// column, ...) is refused on insert. The doubles (t, x, y, ...) are the exception in form, not in
// effect: a STRICT REAL column stores a whole-valued double as an integer, which turns -0.0 into
// +0.0 on the way back, so they are declared ANY with a CHECK that the stored type is 'real'. An
// ANY column applies no conversion: every value is kept exactly as bound, an 8-byte IEEE REAL,
// bit for bit. Logs written before the tables were STRICT have the same columns without these
// checks; the reader checks every value's type as it reads it, so both kinds read the same.
#define BEVSIM_REAL(column) column " ANY NOT NULL CHECK(typeof(" column ") = 'real')"
const char* const kLogSchema =
    "CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL) STRICT;\n"
    "CREATE TABLE IF NOT EXISTS run(\n"
    "  id INTEGER PRIMARY KEY,\n"
    "  scenario TEXT NOT NULL,\n"
    "  seed INTEGER NOT NULL,\n"
    "  network_path TEXT NOT NULL,\n"
    "  network_hash TEXT NOT NULL,\n"
    "  " BEVSIM_REAL("dt") ",\n"
    "  first_frame_id INTEGER NOT NULL,\n"
    "  frame_count INTEGER NOT NULL,\n"
    "  created_at TEXT NOT NULL) STRICT;\n"
    "CREATE TABLE IF NOT EXISTS frame(\n"
    "  id INTEGER PRIMARY KEY,\n"
    "  run_id INTEGER NOT NULL REFERENCES run(id),\n"
    "  idx INTEGER NOT NULL,\n"
    "  " BEVSIM_REAL("t") ") STRICT;\n"
    "CREATE UNIQUE INDEX IF NOT EXISTS frame_by_run ON frame(run_id, idx);\n"
    "CREATE TABLE IF NOT EXISTS actor_state(\n"
    "  frame_id INTEGER NOT NULL,\n"
    "  actor_id TEXT NOT NULL,\n"
    "  kind INTEGER NOT NULL,\n"
    "  " BEVSIM_REAL("x") ", " BEVSIM_REAL("y") ", " BEVSIM_REAL("yaw") ",\n"
    "  " BEVSIM_REAL("speed") ", " BEVSIM_REAL("accel") ",\n"
    "  " BEVSIM_REAL("length") ", " BEVSIM_REAL("width") ",\n"
    "  PRIMARY KEY(frame_id, actor_id)) STRICT, WITHOUT ROWID;\n"
    "CREATE TABLE IF NOT EXISTS signal_state(\n"
    "  frame_id INTEGER NOT NULL,\n"
    "  lane_id TEXT NOT NULL,\n"
    "  state INTEGER NOT NULL,\n"
    "  PRIMARY KEY(frame_id, lane_id)) STRICT, WITHOUT ROWID;\n"
    "CREATE TABLE IF NOT EXISTS scene(\n"
    "  id INTEGER PRIMARY KEY,\n"
    "  run_id INTEGER NOT NULL REFERENCES run(id),\n"
    "  ego_id TEXT NOT NULL,\n"
    "  first_frame INTEGER NOT NULL,\n"
    "  last_frame INTEGER NOT NULL,\n"
    "  frame_count INTEGER NOT NULL,\n"
    "  " BEVSIM_REAL("duration") ") STRICT;\n"
    "CREATE INDEX IF NOT EXISTS scene_by_run ON scene(run_id);\n"
    "CREATE INDEX IF NOT EXISTS scene_by_ego ON scene(ego_id);\n"
    "CREATE TABLE IF NOT EXISTS scene_route(\n"
    "  scene_id INTEGER PRIMARY KEY REFERENCES scene(id),\n"
    "  edges TEXT NOT NULL) STRICT;\n";
#undef BEVSIM_REAL

std::string column_text(sqlite3_stmt* s, int i) {
  // sqlite3_column_text returns NULL for an SQL NULL; a std::string from nullptr is UB.
  const unsigned char* p = sqlite3_column_text(s, i);
  return p ? std::string(reinterpret_cast<const char*>(p),
                         static_cast<std::size_t>(sqlite3_column_bytes(s, i)))
           : std::string();
}

const char* storage_class_name(int sqlite_type) {
  switch (sqlite_type) {
    case SQLITE_INTEGER:
      return "INTEGER";
    case SQLITE_FLOAT:
      return "REAL";
    case SQLITE_TEXT:
      return "TEXT";
    case SQLITE_BLOB:
      return "BLOB";
    default:
      return "NULL";
  }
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
