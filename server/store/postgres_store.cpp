#include "server/store/postgres_store.hpp"

#include <spdlog/spdlog.h>

#include <stdexcept>

namespace gridsweep::server {
namespace {

// Advisory lock keys: any two numbers no other user of the database takes.
constexpr const char* kMigrationLock = "727100001";
constexpr const char* kPruneLock = "727100002";

/// Schema steps in order; version N is the Nth. A step is never edited
/// once released: a change is a new step.
const std::vector<const char*>& migrations() {
  static const std::vector<const char*> kSteps = {
      // 1: plans (also the async job queue) and idempotency keys.
      "CREATE TABLE plans ("
      " seq bigserial NOT NULL UNIQUE, id text PRIMARY KEY, status text NOT NULL,"
      " submitted_ms bigint NOT NULL, finished_ms bigint NOT NULL DEFAULT 0,"
      " error text NOT NULL DEFAULT '', summary text NOT NULL DEFAULT '', request text NOT NULL,"
      " result text NOT NULL DEFAULT '', repair_of text NOT NULL DEFAULT '',"
      " lease_owner text NOT NULL DEFAULT '', lease_until timestamptz, lease_token bigint NOT NULL DEFAULT "
      "0);"
      "CREATE INDEX plans_by_time ON plans (submitted_ms DESC, seq DESC);"
      "CREATE INDEX plans_by_original ON plans (repair_of);"
      "CREATE INDEX plans_waiting ON plans (submitted_ms, seq) WHERE status IN ('queued', 'running');"
      "CREATE TABLE idempotency_keys (key text PRIMARY KEY, plan_id text NOT NULL, created_ms bigint NOT "
      "NULL);"
      "CREATE INDEX idempotency_keys_by_age ON idempotency_keys (created_ms);",
  };
  return kSteps;
}

constexpr const char* kPlanColumns =
    "id, status, submitted_ms, finished_ms, error, summary, request, result, repair_of";

StoredPlan read_plan(const PgRows& rows, int row, bool with_documents) {
  StoredPlan plan;
  plan.id = rows.text(row, 0);
  plan.status = status_from(rows.text(row, 1));
  plan.submitted_ms = rows.integer(row, 2);
  plan.finished_ms = rows.integer(row, 3);
  plan.error = rows.text(row, 4);
  plan.summary = rows.text(row, 5);
  if (with_documents) {
    plan.request = rows.text(row, 6);
    plan.result = rows.text(row, 7);
    plan.repair_of = rows.text(row, 8);
  }
  return plan;
}

std::string number(std::int64_t value) { return std::to_string(value); }

}  // namespace

PostgresStore::PostgresStore(const std::string& uri, const std::string& password, int connections)
    : redacted_uri_(redact_uri(uri)), pool_(uri, password, connections) {
  migrate();
}

int PostgresStore::latest_schema_version() { return static_cast<int>(migrations().size()); }

void PostgresStore::migrate() {
  auto connection = pool_.acquire();
  // A session lock: each step commits on its own, and a replica that
  // starts meanwhile waits here, then finds nothing left to do.
  connection->exec("SELECT pg_advisory_lock($1::bigint)", {kMigrationLock});
  try {
    connection->exec(
        "CREATE TABLE IF NOT EXISTS gridsweep_schema_version ("
        " version integer PRIMARY KEY, applied_at timestamptz NOT NULL DEFAULT now())");
    const int current = static_cast<int>(
        connection->exec("SELECT coalesce(max(version), 0) FROM gridsweep_schema_version").integer(0, 0));
    if (current > latest_schema_version()) {
      spdlog::warn("plan store schema is version {}, newer than this binary's {}", current,
                   latest_schema_version());
    }
    for (int version = current + 1; version <= latest_schema_version(); ++version) {
      in_transaction(*connection, [&] {
        connection->exec(migrations()[static_cast<std::size_t>(version - 1)]);
        connection->exec("INSERT INTO gridsweep_schema_version (version) VALUES ($1::integer)",
                         {number(version)});
      });
      spdlog::info("plan store migrated to schema version {}", version);
    }
  } catch (...) {
    connection->exec("SELECT pg_advisory_unlock($1::bigint)", {kMigrationLock});
    throw;
  }
  connection->exec("SELECT pg_advisory_unlock($1::bigint)", {kMigrationLock});
}

void PostgresStore::ping() { pool_.acquire()->exec("SELECT 1"); }

void PostgresStore::insert(const StoredPlan& plan) {
  pool_.acquire()->exec(
      "INSERT INTO plans (id, status, submitted_ms, finished_ms, error, summary, request, result, repair_of)"
      " VALUES ($1, $2, $3::bigint, $4::bigint, $5, $6, $7, $8, $9)",
      {plan.id, std::string(to_string(plan.status)), number(plan.submitted_ms), number(plan.finished_ms),
       plan.error, plan.summary, plan.request, plan.result, plan.repair_of});
}

bool PostgresStore::mark_running(const std::string& id) {
  return pool_.acquire()
             ->exec("UPDATE plans SET status = 'running' WHERE id = $1 AND status = 'queued'", {id})
             .affected() > 0;
}

bool PostgresStore::finish(const StoredPlan& plan) {
  return pool_.acquire()
             ->exec(
                 "UPDATE plans SET status = $2, finished_ms = $3::bigint, error = $4, summary = $5, result = "
                 "$6,"
                 " lease_owner = '', lease_until = NULL WHERE id = $1",
                 {plan.id, std::string(to_string(plan.status)), number(plan.finished_ms), plan.error,
                  plan.summary, plan.result})
             .affected() > 0;
}

std::optional<StoredPlan> PostgresStore::find(const std::string& id) {
  const PgRows rows = pool_.acquire()->exec(
      ("SELECT " + std::string(kPlanColumns) + " FROM plans WHERE id = $1").c_str(), {id});
  if (rows.size() == 0) return std::nullopt;
  return read_plan(rows, 0, true);
}

PlanPage PostgresStore::page(const PlanFilter& filter) {
  // One plan more than the page holds tells whether another page follows.
  const PgRows rows = pool_.acquire()->exec(
      "SELECT id, status, submitted_ms, finished_ms, error, summary, seq FROM plans"
      " WHERE ($1::integer = 0 OR (submitted_ms, seq) < ($2::bigint, $3::bigint)) AND ($4 = '' OR status = "
      "$4)"
      " ORDER BY submitted_ms DESC, seq DESC LIMIT $5::bigint",
      {filter.after ? "1" : "0", number(filter.after ? filter.after->submitted_ms : 0),
       number(filter.after ? filter.after->rowid : 0),
       filter.status ? std::string(to_string(*filter.status)) : std::string(), number(filter.limit + 1)});
  PlanPage page;
  for (int row = 0; row < rows.size(); ++row) {
    if (page.plans.size() == static_cast<std::size_t>(filter.limit)) {
      page.next = PageKey{rows.integer(row - 1, 2), rows.integer(row - 1, 6)};
      break;
    }
    page.plans.push_back(read_plan(rows, row, false));
  }
  return page;
}

bool PostgresStore::remove(const std::string& id) {
  return pool_.acquire()->exec("DELETE FROM plans WHERE id = $1", {id}).affected() > 0;
}

std::vector<std::string> PostgresStore::repairs_of(const std::string& id) {
  const PgRows rows =
      pool_.acquire()->exec("SELECT id FROM plans WHERE repair_of = $1 ORDER BY submitted_ms, seq", {id});
  std::vector<std::string> ids;
  ids.reserve(static_cast<std::size_t>(rows.size()));
  for (int row = 0; row < rows.size(); ++row) ids.push_back(rows.text(row, 0));
  return ids;
}

void PostgresStore::requeue_running() {
  pool_.acquire()->exec(
      "UPDATE plans SET status = 'queued', lease_owner = '', lease_until = NULL WHERE status = 'running'");
}

std::vector<StoredPlan> PostgresStore::unfinished() {
  const PgRows rows =
      pool_.acquire()->exec(("SELECT " + std::string(kPlanColumns) +
                             " FROM plans WHERE status IN ('queued', 'running') ORDER BY submitted_ms, seq")
                                .c_str());
  std::vector<StoredPlan> plans;
  plans.reserve(static_cast<std::size_t>(rows.size()));
  for (int row = 0; row < rows.size(); ++row) plans.push_back(read_plan(rows, row, true));
  return plans;
}

int PostgresStore::prune(int max_count, std::int64_t oldest_ms) {
  auto connection = pool_.acquire();
  // A transaction lock: the replica that gets it prunes for all, the
  // others skip this round instead of deleting the same rows again.
  return in_transaction(*connection, [&] {
    if (connection->exec("SELECT pg_try_advisory_xact_lock($1::bigint)", {kPruneLock}).text(0, 0) != "t") {
      return -1;
    }
    const int by_age =
        connection
            ->exec("DELETE FROM plans WHERE status IN ('done', 'failed') AND submitted_ms < $1::bigint",
                   {number(oldest_ms)})
            .affected();
    const int by_count =
        connection
            ->exec(
                "DELETE FROM plans WHERE status IN ('done', 'failed') AND id NOT IN"
                " (SELECT id FROM plans ORDER BY submitted_ms DESC, seq DESC LIMIT $1::bigint)",
                {number(max_count)})
            .affected();
    return by_age + by_count;
  });
}

std::optional<ClaimedPlan> PostgresStore::claim(const std::string& owner, std::int64_t lease_ms) {
  // SKIP LOCKED: replicas claiming at once each take a different row
  // instead of queueing behind one another's lock.
  const PgRows rows = pool_.acquire()->exec(
      ("UPDATE plans SET status = 'running', lease_owner = $1,"
       " lease_until = now() + $2::bigint * interval '1 millisecond', lease_token = lease_token + 1"
       " WHERE id = (SELECT id FROM plans WHERE status = 'queued' OR (status = 'running' AND lease_until < "
       "now())"
       " ORDER BY submitted_ms, seq LIMIT 1 FOR UPDATE SKIP LOCKED) RETURNING " +
       std::string(kPlanColumns) + ", lease_token")
          .c_str(),
      {owner, number(lease_ms)});
  if (rows.size() == 0) return std::nullopt;
  return ClaimedPlan{read_plan(rows, 0, true), rows.integer(0, 9)};
}

bool PostgresStore::renew(const std::string& id, std::int64_t token, std::int64_t lease_ms) {
  return pool_.acquire()
             ->exec(
                 "UPDATE plans SET lease_until = now() + $3::bigint * interval '1 millisecond'"
                 " WHERE id = $1 AND lease_token = $2::bigint AND status = 'running'",
                 {id, number(token), number(lease_ms)})
             .affected() > 0;
}

bool PostgresStore::finish_claimed(const StoredPlan& plan, std::int64_t token) {
  return pool_.acquire()
             ->exec(
                 "UPDATE plans SET status = $2, finished_ms = $3::bigint, error = $4, summary = $5, result = "
                 "$6,"
                 " lease_owner = '', lease_until = NULL"
                 " WHERE id = $1 AND lease_token = $7::bigint AND status = 'running'",
                 {plan.id, std::string(to_string(plan.status)), number(plan.finished_ms), plan.error,
                  plan.summary, plan.result, number(token)})
             .affected() > 0;
}

bool PostgresStore::release(const std::string& id, std::int64_t token) {
  return pool_.acquire()
             ->exec(
                 "UPDATE plans SET status = 'queued', lease_owner = '', lease_until = NULL"
                 " WHERE id = $1 AND lease_token = $2::bigint AND status = 'running'",
                 {id, number(token)})
             .affected() > 0;
}

int PostgresStore::queue_depth() {
  return static_cast<int>(pool_.acquire()
                              ->exec("SELECT count(*) FROM plans WHERE status = 'queued'"
                                     " OR (status = 'running' AND lease_until < now())")
                              .integer(0, 0));
}

void PostgresStore::remember_key(const std::string& key, const std::string& plan_id, std::int64_t at_ms) {
  pool_.acquire()->exec(
      "INSERT INTO idempotency_keys (key, plan_id, created_ms) VALUES ($1, $2, $3::bigint)"
      " ON CONFLICT (key) DO UPDATE SET plan_id = excluded.plan_id, created_ms = excluded.created_ms",
      {key, plan_id, number(at_ms)});
}

std::optional<std::string> PostgresStore::plan_of_key(const std::string& key, std::int64_t since_ms) {
  const PgRows rows = pool_.acquire()->exec(
      "SELECT plan_id FROM idempotency_keys WHERE key = $1 AND created_ms >= $2::bigint",
      {key, number(since_ms)});
  if (rows.size() == 0) return std::nullopt;
  return rows.text(0, 0);
}

void PostgresStore::forget_key(const std::string& key) {
  pool_.acquire()->exec("DELETE FROM idempotency_keys WHERE key = $1", {key});
}

void PostgresStore::forget_keys_before(std::int64_t oldest_ms) {
  pool_.acquire()->exec("DELETE FROM idempotency_keys WHERE created_ms < $1::bigint", {number(oldest_ms)});
}

}  // namespace gridsweep::server
