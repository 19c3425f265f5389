// One contract for every PlanStore: the same cases run on SQLite and on a
// PostgreSQL server the test starts itself (ctest label postgres).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

#include "postgres_instance.hpp"
#include "server/store/open_store.hpp"
#include "server/store/postgres_store.hpp"
#include "server/store/sqlite_store.hpp"
#include "support.hpp"

namespace gridsweep::server::testing {
namespace {

struct StoreKind {
  std::string name;
  bool postgres;
};

StoredPlan queued_plan(const std::string& id, std::int64_t submitted_ms) {
  StoredPlan plan;
  plan.id = id;
  plan.submitted_ms = submitted_ms;
  plan.request = R"({"map":")" + id + R"("})";
  return plan;
}

StoredPlan done_plan(const std::string& id, std::int64_t submitted_ms) {
  StoredPlan plan = queued_plan(id, submitted_ms);
  plan.status = PlanStatus::kDone;
  plan.finished_ms = submitted_ms + 5;
  plan.result = R"({"id":")" + id + R"("})";
  plan.summary = R"({"robots":1})";
  return plan;
}

class StoreContract : public ::testing::TestWithParam<StoreKind> {
 protected:
  void SetUp() override {
    if (GetParam().postgres) {
      PostgresInstance* server = PostgresInstance::get();
      if (server == nullptr) GTEST_SKIP() << "SKIPPED, NOT TESTED: " << PostgresInstance::skip_reason();
      uri_ = server->create_database();
      password_ = server->password();
    }
    store_ = open();
  }

  /// Another handle on the same store, as another replica or a restart has.
  std::unique_ptr<PlanStore> open() const {
    if (GetParam().postgres) return std::make_unique<PostgresStore>(uri_, password_, 4);
    return std::make_unique<SqliteStore>(dir_.path() + "/plans.sqlite3");
  }

  TempDir dir_;
  std::string uri_;
  std::string password_;
  std::unique_ptr<PlanStore> store_;
};

TEST_P(StoreContract, APlanReadsBackAsItWasWritten) {
  StoredPlan plan = done_plan("a1", 1000);
  plan.error = "";
  plan.repair_of = "a0";
  plan.request = "{\"name\":\"caf\xC3\xA9 \\u0000 \\\"quoted\\\"\"}";
  store_->insert(plan);
  const auto found = open()->find("a1");
  ASSERT_TRUE(found);
  EXPECT_EQ(found->id, "a1");
  EXPECT_EQ(found->status, PlanStatus::kDone);
  EXPECT_EQ(found->submitted_ms, 1000);
  EXPECT_EQ(found->finished_ms, 1005);
  EXPECT_EQ(found->request, plan.request);
  EXPECT_EQ(found->result, plan.result);
  EXPECT_EQ(found->summary, plan.summary);
  EXPECT_EQ(found->repair_of, "a0");
  EXPECT_FALSE(store_->find("nope"));
  EXPECT_THROW(store_->insert(plan), std::runtime_error) << "an id is stored once";
}

TEST_P(StoreContract, FinishAndRemoveSayWhetherThePlanWasThere) {
  store_->insert(queued_plan("b1", 10));
  EXPECT_TRUE(store_->mark_running("b1"));
  EXPECT_FALSE(store_->mark_running("b1")) << "only a queued plan starts running";
  StoredPlan failed = queued_plan("b1", 10);
  failed.status = PlanStatus::kFailed;
  failed.finished_ms = 20;
  failed.error = R"({"status":504})";
  EXPECT_TRUE(store_->finish(failed));
  EXPECT_EQ(store_->find("b1")->error, failed.error);
  EXPECT_TRUE(store_->remove("b1"));
  EXPECT_FALSE(store_->remove("b1"));
  EXPECT_FALSE(store_->finish(failed)) << "a deleted plan stays deleted";
}

TEST_P(StoreContract, PagesListEveryPlanOnceNewestFirst) {
  // Equal submission times are ordered by insertion.
  const std::vector<std::int64_t> times = {5, 1, 3, 3, 3, 9, 2, 7};
  for (std::size_t i = 0; i < times.size(); ++i) {
    StoredPlan plan = i % 2 == 0 ? done_plan("p" + std::to_string(i), times[i])
                                 : queued_plan("p" + std::to_string(i), times[i]);
    store_->insert(plan);
  }
  std::vector<std::string> seen;
  PlanFilter filter;
  filter.limit = 3;
  std::int64_t previous = 1'000;
  for (int pages = 0; pages < 10; ++pages) {
    const PlanPage page = store_->page(filter);
    for (const auto& plan : page.plans) {
      EXPECT_LE(plan.submitted_ms, previous) << plan.id;
      EXPECT_TRUE(plan.request.empty()) << "listings carry no request";
      previous = plan.submitted_ms;
      seen.push_back(plan.id);
    }
    if (!page.next) break;
    filter.after = page.next;
  }
  EXPECT_EQ(seen, (std::vector<std::string>{"p5", "p7", "p0", "p4", "p3", "p2", "p6", "p1"}));
  PlanFilter done;
  done.status = PlanStatus::kDone;
  const PlanPage only_done = store_->page(done);
  ASSERT_EQ(only_done.plans.size(), 4u);
  EXPECT_FALSE(only_done.next);
  for (const auto& plan : only_done.plans) EXPECT_EQ(plan.status, PlanStatus::kDone);
}

TEST_P(StoreContract, RepairsAreListedOldestFirst) {
  store_->insert(done_plan("orig", 1));
  for (const auto& [id, at] : std::vector<std::pair<std::string, std::int64_t>>{{"r2", 30}, {"r1", 20}}) {
    StoredPlan repair = done_plan(id, at);
    repair.repair_of = "orig";
    store_->insert(repair);
  }
  EXPECT_EQ(store_->repairs_of("orig"), (std::vector<std::string>{"r1", "r2"}));
  EXPECT_TRUE(store_->repairs_of("r1").empty());
}

TEST_P(StoreContract, PruningKeepsUnfinishedPlans) {
  store_->insert(done_plan("old", 100));
  store_->insert(queued_plan("old-queued", 100));
  for (int i = 0; i < 5; ++i) store_->insert(done_plan("new" + std::to_string(i), 1000 + i));
  EXPECT_EQ(store_->prune(3, 500), 1 + 2) << "one too old, two beyond the count";
  EXPECT_TRUE(store_->find("old-queued"));
  EXPECT_FALSE(store_->find("old"));
  EXPECT_FALSE(store_->find("new0"));
  EXPECT_FALSE(store_->find("new1"));
  EXPECT_TRUE(store_->find("new4"));
}

TEST_P(StoreContract, IdempotencyKeysNameTheirPlanUntilForgotten) {
  store_->remember_key("k1", "plan-a", 1000);
  EXPECT_EQ(store_->plan_of_key("k1", 900), "plan-a");
  EXPECT_FALSE(store_->plan_of_key("k1", 1001)) << "a key older than the window is not used";
  store_->remember_key("k1", "plan-b", 2000);
  EXPECT_EQ(store_->plan_of_key("k1", 0), "plan-b");
  store_->remember_key("k2", "plan-c", 500);
  store_->forget_keys_before(1000);
  EXPECT_FALSE(store_->plan_of_key("k2", 0));
  EXPECT_TRUE(store_->plan_of_key("k1", 0));
  store_->forget_key("k1");
  EXPECT_FALSE(store_->plan_of_key("k1", 0));
}

TEST_P(StoreContract, UnfinishedPlansAreRequeuedOldestFirst) {
  store_->insert(queued_plan("u2", 20));
  store_->insert(queued_plan("u1", 10));
  store_->insert(done_plan("d", 5));
  store_->mark_running("u2");
  store_->requeue_running();
  const auto unfinished = store_->unfinished();
  ASSERT_EQ(unfinished.size(), 2u);
  EXPECT_EQ(unfinished[0].id, "u1");
  EXPECT_EQ(unfinished[1].id, "u2");
  EXPECT_EQ(unfinished[1].status, PlanStatus::kQueued);
  EXPECT_FALSE(unfinished[0].request.empty());
}

TEST_P(StoreContract, AClaimTakesTheOldestQueuedPlanOnce) {
  store_->insert(queued_plan("c2", 20));
  store_->insert(queued_plan("c1", 10));
  store_->insert(done_plan("c0", 5));
  EXPECT_EQ(store_->queue_depth(), 2);
  const auto first = store_->claim("replica-a", 60'000);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->plan.id, "c1");
  EXPECT_EQ(first->plan.request, queued_plan("c1", 10).request);
  EXPECT_EQ(store_->find("c1")->status, PlanStatus::kRunning);
  const auto second = open()->claim("replica-b", 60'000);
  ASSERT_TRUE(second);
  EXPECT_EQ(second->plan.id, "c2");
  EXPECT_FALSE(store_->claim("replica-a", 60'000)) << "nothing is left to claim";
  EXPECT_EQ(store_->queue_depth(), 0);
}

TEST_P(StoreContract, ConcurrentClaimersTakeEveryPlanExactlyOnce) {
  constexpr int kPlans = 60;
  for (int i = 0; i < kPlans; ++i) store_->insert(queued_plan(fmt::format("q{}", i), i));
  std::mutex mutex;
  std::multiset<std::string> claimed;
  std::vector<std::thread> claimers;
  claimers.reserve(4);
  for (int c = 0; c < 4; ++c) {
    claimers.emplace_back([&, c] {
      auto handle = open();
      while (auto got = handle->claim(fmt::format("replica-{}", c), 60'000)) {
        StoredPlan done = got->plan;
        done.status = PlanStatus::kDone;
        EXPECT_TRUE(handle->finish_claimed(done, got->token));
        std::lock_guard lock(mutex);
        claimed.insert(got->plan.id);
      }
    });
  }
  for (auto& claimer : claimers) claimer.join();
  ASSERT_EQ(claimed.size(), static_cast<std::size_t>(kPlans));
  for (int i = 0; i < kPlans; ++i) EXPECT_EQ(claimed.count(fmt::format("q{}", i)), 1u) << i;
}

TEST_P(StoreContract, AnExpiredLeaseGoesToTheNextClaimantAndOnlyItFinishes) {
  store_->insert(queued_plan("l1", 1));
  const auto first = store_->claim("replica-a", 300);
  ASSERT_TRUE(first);
  EXPECT_TRUE(store_->renew("l1", first->token, 300));
  EXPECT_FALSE(store_->claim("replica-b", 300)) << "a held lease is not taken";
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  EXPECT_EQ(store_->queue_depth(), 1) << "an expired lease counts as waiting";
  const auto second = open()->claim("replica-b", 60'000);
  ASSERT_TRUE(second);
  EXPECT_EQ(second->plan.id, "l1");
  EXPECT_NE(second->token, first->token);
  StoredPlan done = done_plan("l1", 1);
  EXPECT_FALSE(store_->renew("l1", first->token, 300)) << "the first claimant lost it";
  EXPECT_FALSE(store_->finish_claimed(done, first->token)) << "a lost claim cannot report done";
  EXPECT_FALSE(store_->release("l1", first->token));
  EXPECT_TRUE(store_->finish_claimed(done, second->token));
  EXPECT_FALSE(store_->finish_claimed(done, second->token)) << "a plan is done once";
  EXPECT_EQ(store_->find("l1")->status, PlanStatus::kDone);
  EXPECT_FALSE(store_->claim("replica-c", 300)) << "a done plan is not claimed";
}

TEST_P(StoreContract, AReleasedPlanIsQueuedAgainAndADeletedOneEndsItsClaim) {
  store_->insert(queued_plan("r1", 1));
  store_->insert(queued_plan("r2", 2));
  const auto claimed = store_->claim("replica-a", 60'000);
  ASSERT_TRUE(claimed);
  EXPECT_TRUE(store_->release("r1", claimed->token));
  EXPECT_EQ(store_->find("r1")->status, PlanStatus::kQueued);
  const auto again = store_->claim("replica-b", 60'000);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->plan.id, "r1");
  const auto other = store_->claim("replica-b", 60'000);
  ASSERT_TRUE(other);
  EXPECT_TRUE(store_->remove("r2"));
  EXPECT_FALSE(store_->renew("r2", other->token, 60'000))
      << "a deleted plan's renewal fails: its worker stops";
  EXPECT_FALSE(store_->finish_claimed(done_plan("r2", 2), other->token));
  EXPECT_FALSE(store_->find("r2"));
}

TEST_P(StoreContract, ThePingAnswers) { EXPECT_NO_THROW(store_->ping()); }

INSTANTIATE_TEST_SUITE_P(Stores, StoreContract,
                         ::testing::Values(StoreKind{"Sqlite", false}, StoreKind{"Postgres", true}),
                         [](const auto& test) { return test.param.name; });

TEST(PostgresSchema, ReplicasStartingTogetherMigrateOnce) {
  PostgresInstance* server = PostgresInstance::get();
  if (server == nullptr) GTEST_SKIP() << "SKIPPED, NOT TESTED: " << PostgresInstance::skip_reason();
  const std::string uri = server->create_database();
  std::vector<std::thread> replicas;
  std::atomic<int> opened{0};
  replicas.reserve(4);
  for (int i = 0; i < 4; ++i) {
    replicas.emplace_back([&] {
      PostgresStore store(uri, server->password(), 1);
      ++opened;
    });
  }
  for (auto& replica : replicas) replica.join();
  EXPECT_EQ(opened.load(), 4);
  PgConnection check(uri, server->password());
  const PgRows versions = check.exec("SELECT version FROM gridsweep_schema_version ORDER BY version");
  ASSERT_EQ(versions.size(), PostgresStore::latest_schema_version());
  for (int i = 0; i < versions.size(); ++i) EXPECT_EQ(versions.integer(i, 0), i + 1);
}

TEST(PostgresSchema, AWrongPasswordIsRefusedWithoutShowingIt) {
  PostgresInstance* server = PostgresInstance::get();
  if (server == nullptr) GTEST_SKIP() << "SKIPPED, NOT TESTED: " << PostgresInstance::skip_reason();
  try {
    PostgresStore store(server->uri("postgres"), "wrong-password-123", 1);
    FAIL() << "a wrong password must be refused";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).find("wrong-password-123"), std::string::npos) << e.what();
  }
}

TEST(StoreUri, PasswordsAreRedactedForLogs) {
  EXPECT_EQ(redact_uri("postgresql://app:hunter2@db:5432/plans"), "postgresql://app:***@db:5432/plans");
  EXPECT_EQ(redact_uri("postgresql://app@db/plans?sslmode=require&password=hunter2"),
            "postgresql://app@db/plans?sslmode=require&password=***");
  EXPECT_EQ(redact_uri("postgres://db/plans"), "postgres://db/plans");
  EXPECT_TRUE(is_postgres_uri("postgresql://db/plans"));
  EXPECT_TRUE(is_postgres_uri("postgres://db/plans"));
  EXPECT_FALSE(is_postgres_uri("/var/lib/gridsweep/plans.sqlite3"));
}

}  // namespace
}  // namespace gridsweep::server::testing
