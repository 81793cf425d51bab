// SQLite run database (WAL, batched transactions).
#include "recorder/run_database.h"

#include <filesystem>
#include <stdexcept>

namespace skyfed::recorder {

RunDatabase::RunDatabase(const std::string& path) {
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix, ec);
  if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK)
    throw std::runtime_error("cannot open run database " + path);
  // Someone may read the database while the run starts (a test, `sqlite3` on a live run): the
  // switch to WAL needs the lock for a moment, so wait for it instead of failing configure()
  // with "database is locked" (seen in Federation.FederatesExitNonZeroWhenTheOrchestratorIsKilled).
  sqlite3_busy_timeout(db_, 5000);
  exec("PRAGMA journal_mode=WAL");
  exec("PRAGMA synchronous=NORMAL");
  exec(
      "CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT);"
      "CREATE TABLE samples(id INTEGER PRIMARY KEY, topic TEXT NOT NULL, source TEXT NOT NULL,"
      " incarnation INTEGER NOT NULL, seq INTEGER NOT NULL, step INTEGER NOT NULL,"
      " valid_ns INTEGER NOT NULL, key TEXT, json TEXT, cdr BLOB,"
      " UNIQUE(topic, source, incarnation, seq));"
      "CREATE INDEX samples_by_time ON samples(topic, valid_ns);"
      "CREATE TABLE steps(step INTEGER PRIMARY KEY, t_ns INTEGER NOT NULL,"
      " samples INTEGER NOT NULL);");
  if (sqlite3_prepare_v2(db_,
                         "INSERT INTO samples(topic, source, incarnation, seq, step, valid_ns, key,"
                         " json, cdr) VALUES(?,?,?,?,?,?,?,?,?)",
                         -1, &insert_, nullptr) != SQLITE_OK ||
      sqlite3_prepare_v2(db_, "INSERT OR REPLACE INTO steps(step, t_ns, samples) VALUES(?,?,?)", -1,
                         &step_, nullptr) != SQLITE_OK)
    throw std::runtime_error(std::string("run database: ") + sqlite3_errmsg(db_));
  exec("BEGIN");
}

RunDatabase::~RunDatabase() {
  try {
    close();
  } catch (const std::exception&) {
  }
}

void RunDatabase::exec(const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    std::string msg = err ? err : "?";
    sqlite3_free(err);
    throw std::runtime_error("run database: " + msg);
  }
}

void RunDatabase::put_meta(const std::string& key, const std::string& value) {
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db_, "INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)", -1, &st, nullptr);
  sqlite3_bind_text(st, 1, key.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(st, 2, value.c_str(), -1, SQLITE_TRANSIENT);
  const int rc = sqlite3_step(st);
  sqlite3_finalize(st);
  if (rc != SQLITE_DONE) throw std::runtime_error(std::string("run database: ") + sqlite3_errmsg(db_));
}

void RunDatabase::insert(const SampleRow& r) {
  sqlite3_reset(insert_);
  sqlite3_bind_text(insert_, 1, r.topic.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(insert_, 2, r.source.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int64(insert_, 3, r.incarnation);
  sqlite3_bind_int64(insert_, 4, static_cast<sqlite3_int64>(r.seq));
  sqlite3_bind_int64(insert_, 5, static_cast<sqlite3_int64>(r.step));
  sqlite3_bind_int64(insert_, 6, r.valid_ns);
  sqlite3_bind_text(insert_, 7, r.key.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(insert_, 8, r.json.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_blob(insert_, 9, r.cdr.data(), static_cast<int>(r.cdr.size()), SQLITE_TRANSIENT);
  if (sqlite3_step(insert_) != SQLITE_DONE)
    throw std::runtime_error(std::string("run database insert: ") + sqlite3_errmsg(db_));
  ++rows_;
}

void RunDatabase::end_step(std::uint64_t step, std::int64_t t_ns, std::uint64_t samples) {
  sqlite3_reset(step_);
  sqlite3_bind_int64(step_, 1, static_cast<sqlite3_int64>(step));
  sqlite3_bind_int64(step_, 2, t_ns);
  sqlite3_bind_int64(step_, 3, static_cast<sqlite3_int64>(samples));
  if (sqlite3_step(step_) != SQLITE_DONE)
    throw std::runtime_error(std::string("run database: ") + sqlite3_errmsg(db_));
}

void RunDatabase::commit() {
  exec("COMMIT");
  exec("BEGIN");
}

void RunDatabase::close() {
  if (!db_) return;
  exec("COMMIT");
  sqlite3_finalize(insert_);
  sqlite3_finalize(step_);
  sqlite3_close(db_);
  db_ = nullptr;
}

}  // namespace skyfed::recorder
