// Test support: editing a driving log behind bevsim's back, to make the corrupt and old files
// that the reader must refuse or still read. Tests that include this link SQLite.
#pragma once

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <string>

namespace bevsim::test {

// Runs SQL statements on the database at `path`; a failure fails the test.
inline void exec_sql(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* message = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message);
  const std::string why = message ? message : "";
  sqlite3_free(message);
  sqlite3_close(db);
  ASSERT_EQ(rc, SQLITE_OK) << why;
}

// Rebuilds the frame, actor_state and scene tables as bevsim made them before they were STRICT
// (sim/log/schema.cpp): the same columns, no type on the doubles, no checks. Rows are kept.
inline void make_pre_strict_log(const std::string& path) {
  exec_sql(
      path,
      "CREATE TABLE old_actor AS SELECT * FROM actor_state; DROP TABLE actor_state;"
      "CREATE TABLE actor_state(frame_id INTEGER NOT NULL, actor_id TEXT NOT NULL, kind INTEGER "
      "NOT NULL,"
      " x NOT NULL, y NOT NULL, yaw NOT NULL, speed NOT NULL, accel NOT NULL, length NOT NULL,"
      " width NOT NULL, PRIMARY KEY(frame_id, actor_id)) WITHOUT ROWID;"
      "INSERT INTO actor_state SELECT * FROM old_actor; DROP TABLE old_actor;"
      "CREATE TABLE old_frame AS SELECT * FROM frame; DROP TABLE frame;"
      "CREATE TABLE frame(id INTEGER PRIMARY KEY, run_id INTEGER NOT NULL, idx INTEGER NOT NULL, t "
      "NOT NULL);"
      "INSERT INTO frame SELECT * FROM old_frame; DROP TABLE old_frame;"
      "CREATE UNIQUE INDEX frame_by_run ON frame(run_id, idx);"
      "CREATE TABLE old_scene AS SELECT * FROM scene; DROP TABLE scene;"
      "CREATE TABLE scene(id INTEGER PRIMARY KEY, run_id INTEGER NOT NULL, ego_id TEXT NOT NULL,"
      " first_frame INTEGER NOT NULL, last_frame INTEGER NOT NULL, frame_count INTEGER NOT NULL,"
      " duration NOT NULL);"
      "INSERT INTO scene SELECT * FROM old_scene; DROP TABLE old_scene;"
      "CREATE INDEX scene_by_run ON scene(run_id);");
}

}  // namespace bevsim::test
