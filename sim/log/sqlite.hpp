// Internal to sim/log/: the SQLite handle, prepared statements and the checks that every log
// file passes before it is read or appended to. Only sim/log/*.cpp include this (and SQLite).
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>

#include "sim/world/error.hpp"

namespace bevsim::log_detail {

// The CREATE statements of the current format (kLogFormatVersion), in sim/log/schema.cpp.
extern const char* const kLogSchema;

// A second writer waits this long for the first one's run to commit.
inline constexpr int kBusyTimeoutMs = 60000;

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

// The text of column i of the current row ("" for NULL).
std::string column_text(sqlite3_stmt* s, int i);

// The storage class of a column's value as SQL names it ("TEXT", "NULL", ...), for messages.
const char* storage_class_name(int sqlite_type);

// Whether column i of the current row holds a number (REAL or INTEGER) / an INTEGER / TEXT.
// The reader checks every value with these before using it: STRICT tables refuse a value of the
// wrong type on insert, but a log written before they were STRICT accepts anything, and
// sqlite3_column_double() would read TEXT 'abc' as 0.0.
inline bool holds_number(sqlite3_stmt* s, int i) {
  const int type = sqlite3_column_type(s, i);
  return type == SQLITE_FLOAT || type == SQLITE_INTEGER;
}
inline bool holds_integer(sqlite3_stmt* s, int i) {
  return sqlite3_column_type(s, i) == SQLITE_INTEGER;
}
inline bool holds_text(sqlite3_stmt* s, int i) { return sqlite3_column_type(s, i) == SQLITE_TEXT; }

// SQLite, given a short file of garbage, may take it for an empty database and write over it.
// This checks the 16-byte header first and refuses such a file before SQLite touches it.
void check_sqlite_header(const std::string& path);

// Opens `path` with the sqlite3_open_v2 `flags` (NOMUTEX added), extended result codes on and a
// busy timeout of kBusyTimeoutMs.
std::unique_ptr<Connection> open_connection(const std::string& path, int flags);

// Throws the "not a bevsim log" error for the last failure on `c`.
[[noreturn]] void fail_not_a_log(const Connection& c);

// Reads the meta table and refuses a file that is not a bevsim log of this format version.
std::unordered_map<std::string, std::string> read_meta(const Connection& c);

}  // namespace bevsim::log_detail
