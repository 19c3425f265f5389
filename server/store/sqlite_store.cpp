#include "server/store/sqlite_store.hpp"

#include <sqlite3.h>

#include <chrono>
#include <filesystem>
#include <stdexcept>

namespace gridsweep::server {
namespace {

/// A prepared statement that finalises itself.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) {
      throw std::runtime_error(std::string("plan store: ") + sqlite3_errmsg(db));
    }
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int index, const std::string& text) {
    sqlite3_bind_text(stmt_, index, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind(int index, std::int64_t value) {
    sqlite3_bind_int64(stmt_, index, value);
    return *this;
  }
  /// True while a row is available.
  bool step() {
    int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw std::runtime_error(std::string("plan store: ") + sqlite3_errmsg(db_));
  }
  std::string text(int column) const {
    const auto* data = sqlite3_column_text(stmt_, column);
    return data == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(data));
  }
  std::int64_t integer(int column) const { return sqlite3_column_int64(stmt_, column); }
  int changes() const { return sqlite3_changes(db_); }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

std::int64_t epoch_ms() {
  using namespace std::chrono;
  return duration_cast<milliseconds>(system_clock::now().time_since_epoch()).count();
}

StoredPlan read_row(const Statement& row, bool with_documents) {
  StoredPlan plan;
  plan.id = row.text(0);
  plan.status = status_from(row.text(1));
  plan.submitted_ms = row.integer(2);
  plan.finished_ms = row.integer(3);
  plan.error = row.text(4);
  plan.summary = row.text(5);
  if (with_documents) {
    plan.request = row.text(6);
    plan.result = row.text(7);
    plan.repair_of = row.text(8);
  }
  return plan;
}

}  // namespace

PlanStatus status_from(std::string_view text) {
  if (text == "running") return PlanStatus::kRunning;
  if (text == "done") return PlanStatus::kDone;
  if (text == "failed") return PlanStatus::kFailed;
  return PlanStatus::kQueued;
}

std::string_view to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kQueued: return "queued";
    case PlanStatus::kRunning: return "running";
    case PlanStatus::kDone: return "done";
    case PlanStatus::kFailed: return "failed";
  }
  return "queued";
}

SqliteStore::SqliteStore(const std::string& path) : path_(path) {
  const auto folder = std::filesystem::path(path).parent_path();
  if (!folder.empty()) std::filesystem::create_directories(folder);
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX,
                      nullptr) != SQLITE_OK) {
    std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw std::runtime_error("plan store: cannot open " + path + ": " + message);
  }
  sqlite3_busy_timeout(db_, 5000);
  exec("PRAGMA journal_mode=WAL");
  exec("PRAGMA synchronous=FULL");
  exec(
      "CREATE TABLE IF NOT EXISTS plans ("
      " id TEXT PRIMARY KEY, status TEXT NOT NULL, submitted_ms INTEGER NOT NULL,"
      " finished_ms INTEGER NOT NULL DEFAULT 0, error TEXT NOT NULL DEFAULT '',"
      " summary TEXT NOT NULL DEFAULT '', request TEXT NOT NULL, result TEXT NOT NULL DEFAULT '')");
  exec("CREATE INDEX IF NOT EXISTS plans_by_time ON plans (submitted_ms DESC)");
  exec(
      "CREATE TABLE IF NOT EXISTS idempotency_keys ("
      " key TEXT PRIMARY KEY, plan_id TEXT NOT NULL, created_ms INTEGER NOT NULL)");
  // Stores made before repairs or leases existed lack these columns;
  // adding them keeps the rows.
  add_column("repair_of", "TEXT NOT NULL DEFAULT ''");
  add_column("lease_owner", "TEXT NOT NULL DEFAULT ''");
  add_column("lease_until_ms", "INTEGER NOT NULL DEFAULT 0");
  add_column("lease_token", "INTEGER NOT NULL DEFAULT 0");
  exec("CREATE INDEX IF NOT EXISTS plans_by_original ON plans (repair_of)");
}

void SqliteStore::add_column(const char* name, const char* definition) {
  Statement columns(db_, "SELECT 1 FROM pragma_table_info('plans') WHERE name = ?1");
  columns.bind(1, std::string(name));
  if (columns.step()) return;
  exec(("ALTER TABLE plans ADD COLUMN " + std::string(name) + " " + definition).c_str());
}

SqliteStore::~SqliteStore() { sqlite3_close(db_); }

void SqliteStore::ping() {
  std::lock_guard lock(mutex_);
  exec("SELECT 1");
}

void SqliteStore::exec(const char* sql) {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    std::string text = message != nullptr ? message : "unknown error";
    sqlite3_free(message);
    throw std::runtime_error("plan store: " + text);
  }
}

void SqliteStore::insert(const StoredPlan& plan) {
  std::lock_guard lock(mutex_);
  Statement stmt(db_,
                 "INSERT INTO plans (id, status, submitted_ms, finished_ms, error, summary, request, result,"
                 " repair_of) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)");
  stmt.bind(1, plan.id).bind(2, std::string(to_string(plan.status))).bind(3, plan.submitted_ms);
  stmt.bind(4, plan.finished_ms)
      .bind(5, plan.error)
      .bind(6, plan.summary)
      .bind(7, plan.request)
      .bind(8, plan.result)
      .bind(9, plan.repair_of);
  stmt.step();
}

bool SqliteStore::mark_running(const std::string& id) {
  std::lock_guard lock(mutex_);
  Statement stmt(db_, "UPDATE plans SET status = 'running' WHERE id = ?1 AND status = 'queued'");
  stmt.bind(1, id).step();
  return stmt.changes() > 0;
}

bool SqliteStore::finish(const StoredPlan& plan) {
  std::lock_guard lock(mutex_);
  Statement stmt(db_,
                 "UPDATE plans SET status = ?2, finished_ms = ?3, error = ?4, summary = ?5, result = ?6"
                 " WHERE id = ?1");
  stmt.bind(1, plan.id).bind(2, std::string(to_string(plan.status))).bind(3, plan.finished_ms);
  stmt.bind(4, plan.error).bind(5, plan.summary).bind(6, plan.result).step();
  return stmt.changes() > 0;
}

std::optional<StoredPlan> SqliteStore::find(const std::string& id) {
  std::lock_guard lock(mutex_);
  Statement stmt(db_,
                 "SELECT id, status, submitted_ms, finished_ms, error, summary, request, result, repair_of"
                 " FROM plans WHERE id = ?1");
  stmt.bind(1, id);
  if (!stmt.step()) return std::nullopt;
  return read_row(stmt, true);
}

PlanPage SqliteStore::page(const PlanFilter& filter) {
  std::lock_guard lock(mutex_);
  // One plan more than the page holds tells whether another page follows.
  Statement stmt(db_,
                 "SELECT id, status, submitted_ms, finished_ms, error, summary, rowid FROM plans"
                 " WHERE (?1 = 0 OR (submitted_ms, rowid) < (?2, ?3)) AND (?4 = '' OR status = ?4)"
                 " ORDER BY submitted_ms DESC, rowid DESC LIMIT ?5");
  stmt.bind(1, static_cast<std::int64_t>(filter.after ? 1 : 0));
  stmt.bind(2, filter.after ? filter.after->submitted_ms : 0);
  stmt.bind(3, filter.after ? filter.after->rowid : 0);
  stmt.bind(4, filter.status ? std::string(to_string(*filter.status)) : std::string());
  stmt.bind(5, static_cast<std::int64_t>(filter.limit) + 1);
  PlanPage page;
  PageKey last;
  while (stmt.step()) {
    if (page.plans.size() == static_cast<std::size_t>(filter.limit)) {
      page.next = last;
      break;
    }
    page.plans.push_back(read_row(stmt, false));
    last = {stmt.integer(2), stmt.integer(6)};
  }
  return page;
}

bool SqliteStore::remove(const std::string& id) {
  std::lock_guard lock(mutex_);
  Statement stmt(db_, "DELETE FROM plans WHERE id = ?1");
  stmt.bind(1, id).step();
  return stmt.changes() > 0;
}

std::vector<std::string> SqliteStore::repairs_of(const std::string& id) {
  std::lock_guard lock(mutex_);
  Statement stmt(db_, "SELECT id FROM plans WHERE repair_of = ?1 ORDER BY submitted_ms, rowid");
  stmt.bind(1, id);
  std::vector<std::string> ids;
  while (stmt.step()) ids.push_back(stmt.text(0));
  return ids;
}

void SqliteStore::requeue_running() {
  std::lock_guard lock(mutex_);
  exec("UPDATE plans SET status = 'queued' WHERE status = 'running'");
}

std::vector<StoredPlan> SqliteStore::unfinished() {
  std::lock_guard lock(mutex_);
  Statement stmt(db_,
                 "SELECT id, status, submitted_ms, finished_ms, error, summary, request, result, repair_of"
                 " FROM plans WHERE status IN ('queued', 'running') ORDER BY submitted_ms, rowid");
  std::vector<StoredPlan> plans;
  while (stmt.step()) plans.push_back(read_row(stmt, true));
  return plans;
}

int SqliteStore::prune(int max_count, std::int64_t oldest_ms) {
  std::lock_guard lock(mutex_);
  Statement by_age(db_, "DELETE FROM plans WHERE status IN ('done', 'failed') AND submitted_ms < ?1");
  by_age.bind(1, oldest_ms).step();
  int removed = by_age.changes();
  Statement by_count(db_,
                     "DELETE FROM plans WHERE status IN ('done', 'failed') AND id NOT IN"
                     " (SELECT id FROM plans ORDER BY submitted_ms DESC, rowid DESC LIMIT ?1)");
  by_count.bind(1, static_cast<std::int64_t>(max_count)).step();
  return removed + by_count.changes();
}

std::optional<ClaimedPlan> SqliteStore::claim(const std::string& owner, std::int64_t lease_ms) {
  std::lock_guard lock(mutex_);
  const std::int64_t now = epoch_ms();
  // One statement, so no other connection can claim the same row between
  // the choice and the update.
  Statement stmt(db_,
                 "UPDATE plans SET status = 'running', lease_owner = ?1, lease_until_ms = ?2 + ?3,"
                 " lease_token = lease_token + 1 WHERE rowid = (SELECT rowid FROM plans"
                 " WHERE status = 'queued' OR (status = 'running' AND lease_until_ms < ?2)"
                 " ORDER BY submitted_ms, rowid LIMIT 1)"
                 " RETURNING id, status, submitted_ms, finished_ms, error, summary, request, result,"
                 " repair_of, lease_token");
  stmt.bind(1, owner).bind(2, now).bind(3, lease_ms);
  if (!stmt.step()) return std::nullopt;
  ClaimedPlan claimed{read_row(stmt, true), stmt.integer(9)};
  while (stmt.step()) {
  }
  return claimed;
}

bool SqliteStore::renew(const std::string& id, std::int64_t token, std::int64_t lease_ms) {
  std::lock_guard lock(mutex_);
  Statement stmt(
      db_, "UPDATE plans SET lease_until_ms = ?3 WHERE id = ?1 AND lease_token = ?2 AND status = 'running'");
  stmt.bind(1, id).bind(2, token).bind(3, epoch_ms() + lease_ms).step();
  return stmt.changes() > 0;
}

bool SqliteStore::finish_claimed(const StoredPlan& plan, std::int64_t token) {
  std::lock_guard lock(mutex_);
  Statement stmt(
      db_,
      "UPDATE plans SET status = ?2, finished_ms = ?3, error = ?4, summary = ?5, result = ?6,"
      " lease_owner = '', lease_until_ms = 0 WHERE id = ?1 AND lease_token = ?7 AND status = 'running'");
  stmt.bind(1, plan.id).bind(2, std::string(to_string(plan.status))).bind(3, plan.finished_ms);
  stmt.bind(4, plan.error).bind(5, plan.summary).bind(6, plan.result).bind(7, token).step();
  return stmt.changes() > 0;
}

bool SqliteStore::release(const std::string& id, std::int64_t token) {
  std::lock_guard lock(mutex_);
  Statement stmt(db_,
                 "UPDATE plans SET status = 'queued', lease_owner = '', lease_until_ms = 0"
                 " WHERE id = ?1 AND lease_token = ?2 AND status = 'running'");
  stmt.bind(1, id).bind(2, token).step();
  return stmt.changes() > 0;
}

int SqliteStore::queue_depth() {
  std::lock_guard lock(mutex_);
  Statement stmt(db_,
                 "SELECT count(*) FROM plans WHERE status = 'queued'"
                 " OR (status = 'running' AND lease_until_ms < ?1)");
  stmt.bind(1, epoch_ms());
  stmt.step();
  return static_cast<int>(stmt.integer(0));
}

void SqliteStore::remember_key(const std::string& key, const std::string& plan_id, std::int64_t at_ms) {
  std::lock_guard lock(mutex_);
  Statement stmt(db_,
                 "INSERT OR REPLACE INTO idempotency_keys (key, plan_id, created_ms) VALUES (?1, ?2, ?3)");
  stmt.bind(1, key).bind(2, plan_id).bind(3, at_ms).step();
}

std::optional<std::string> SqliteStore::plan_of_key(const std::string& key, std::int64_t since_ms) {
  std::lock_guard lock(mutex_);
  Statement stmt(db_, "SELECT plan_id FROM idempotency_keys WHERE key = ?1 AND created_ms >= ?2");
  stmt.bind(1, key).bind(2, since_ms);
  if (!stmt.step()) return std::nullopt;
  return stmt.text(0);
}

void SqliteStore::forget_key(const std::string& key) {
  std::lock_guard lock(mutex_);
  Statement stmt(db_, "DELETE FROM idempotency_keys WHERE key = ?1");
  stmt.bind(1, key).step();
}

void SqliteStore::forget_keys_before(std::int64_t oldest_ms) {
  std::lock_guard lock(mutex_);
  Statement stmt(db_, "DELETE FROM idempotency_keys WHERE created_ms < ?1");
  stmt.bind(1, oldest_ms).step();
}

}  // namespace gridsweep::server
