#pragma once

#include <string>

#include "server/store/pg_connection.hpp"
#include "server/store/plan_store.hpp"

namespace gridsweep::server {

/// The shared plan store on PostgreSQL, for several replicas behind one
/// load balancer: any replica answers any route, and async plans are a job
/// queue in the plans table (claimed with FOR UPDATE SKIP LOCKED, held by
/// a lease). Lease times are the database's clock, so replicas' clocks
/// need not agree.
class PostgresStore final : public PlanStore {
 public:
  /// Connects and migrates the schema under an advisory lock, so replicas
  /// starting together do not race; throws std::runtime_error.
  PostgresStore(const std::string& uri, const std::string& password, int connections);

  bool shared() const override { return true; }
  std::string description() const override { return redacted_uri_; }
  void ping() override;

  void insert(const StoredPlan& plan) override;
  bool mark_running(const std::string& id) override;
  bool finish(const StoredPlan& plan) override;
  std::optional<StoredPlan> find(const std::string& id) override;
  PlanPage page(const PlanFilter& filter) override;
  bool remove(const std::string& id) override;
  std::vector<std::string> repairs_of(const std::string& id) override;
  void requeue_running() override;
  std::vector<StoredPlan> unfinished() override;
  int prune(int max_count, std::int64_t oldest_ms) override;

  std::optional<ClaimedPlan> claim(const std::string& owner, std::int64_t lease_ms) override;
  bool renew(const std::string& id, std::int64_t token, std::int64_t lease_ms) override;
  bool finish_claimed(const StoredPlan& plan, std::int64_t token) override;
  bool release(const std::string& id, std::int64_t token) override;
  int queue_depth() override;

  void remember_key(const std::string& key, const std::string& plan_id, std::int64_t at_ms) override;
  std::optional<std::string> plan_of_key(const std::string& key, std::int64_t since_ms) override;
  void forget_key(const std::string& key) override;
  void forget_keys_before(std::int64_t oldest_ms) override;

  /// The schema version this binary migrates to.
  static int latest_schema_version();

 private:
  void migrate();
  const std::string redacted_uri_;
  PgPool pool_;
};

}  // namespace gridsweep::server
